#include "core/dynamics/Ros2Integrator.h"

#include "core/dynamics/RosenbrockStepControl.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace rotorsim {

namespace {
const double kGamma = 1.0 + 1.0 / std::sqrt(2.0);
using namespace rosenbrock;  // controller constants, error norm, first step, difference Jacobian
}  // namespace

Ros2Integrator::Ros2Integrator(OdeSystem& system, const IntegratorOptions& options)
    : system_(system), options_(options) {
  n_ = system.dimension();
  if (n_ <= 0) throw std::invalid_argument("ros2: system dimension must be > 0");
  if (!(options.relativeTolerance > 0)) throw std::invalid_argument("ros2: relative tolerance must be > 0");
  if (!options.absoluteTolerances.empty() && static_cast<int>(options.absoluteTolerances.size()) != n_)
    throw std::invalid_argument("ros2: absoluteTolerances needs one entry per component");
  for (auto* v : {&y_, &f0_, &f2_, &fJac_, &k1_, &k2_, &yStage_, &yNew_, &err_, &atol_}) v->setZero(n_);
  for (int i = 0; i < n_; ++i)
    atol_[i] = options.absoluteTolerances.empty() ? options.absoluteTolerance : options.absoluteTolerances[i];
  for (int i = 0; i < n_; ++i)
    if (!(atol_[i] > 0)) throw std::invalid_argument("ros2: absolute tolerances must be > 0");
  jac_.setZero(n_, n_);
  w_.setZero(n_, n_);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n_);
}

void Ros2Integrator::initialize(double t0, std::span<const double> y0) {
  if (static_cast<int>(y0.size()) != n_) throw std::invalid_argument("ros2: initial state has the wrong size");
  t_ = t0;
  for (int i = 0; i < n_; ++i) y_[i] = y0[i];
  h_ = 0.0;
  f0Valid_ = false;
  jacobianAge_ = -1;
  rejectedInARow_ = 0;
  stats_ = {};
}

void Ros2Integrator::restore(double t, std::span<const double> y, std::span<const double> controller) {
  initialize(t, y);
  if (!controller.empty()) h_ = controller[0];
}

bool Ros2Integrator::evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
  ++stats_.rhsEvaluations;
  const bool ok = system_.rhs(t, {y.data(), static_cast<size_t>(n_)}, {f.data(), static_cast<size_t>(n_)});
  if (ok && !f.allFinite()) return false;
  if (!ok) ++stats_.failedRhs;
  return ok;
}

bool Ros2Integrator::computeJacobian(double t) {
  // Forward differences, one column per component, about (t, y_n). t is the end of the
  // step about to be taken, not t_n: a film's right-hand side at t_n is the limit of a
  // zero-length film step (fraction frozen), whereas at t_n + h it responds the way the
  // step will see it. Any matrix keeps ROS2's order; this one keeps it stable too.
  // The system's own Jacobian first, without f: a run-up solves the films at that point
  // itself, or takes them from solves it already has (films without history).
  const size_t n = static_cast<size_t>(n_);
  if (system_.jacobian(t, {y_.data(), n}, {}, {jac_.data(), n * n})) {
    ++stats_.jacobianEvaluations;
    jacobianAge_ = 0;
    return jac_.allFinite();
  }
  if (!evaluate(t, y_, fJac_)) return false;
  const auto eval = [this](double tt, const Eigen::VectorXd& yy, Eigen::VectorXd& ff) { return evaluate(tt, yy, ff); };
  if (!forwardDifferenceJacobian(eval, t, y_, fJac_, atol_, options_.relativeTolerance, yStage_, f2_, jac_))
    return false;
  ++stats_.jacobianEvaluations;
  jacobianAge_ = 0;
  return true;
}

double Ros2Integrator::errorNorm() const {
  return rosenbrock::errorNorm(err_, y_, yNew_, atol_, options_.relativeTolerance);
}

double Ros2Integrator::initialStep() {
  return options_.initialStep > 0 ? options_.initialStep
                                  : rosenbrock::initialStep(y_, f0_, atol_, options_.relativeTolerance);
}

void Ros2Integrator::advanceTo(double tOut) {
  if (!(tOut > t_)) throw std::invalid_argument("ros2: output time must be after the current time");
  const double span = std::max(std::abs(tOut), 1.0);
  const double minStep = options_.minStep > 0 ? options_.minStep : 1e-14 * span;
  while (t_ < tOut) {
    if (!f0Valid_) {
      if (!evaluate(t_, y_, f0_))
        throw IntegrationError(fmt::format("ros2: right-hand side fails at the accepted state t = {:.6g}", t_));
      f0Valid_ = true;
    }
    if (h_ <= 0.0) h_ = initialStep();
    if (options_.maxStep > 0) h_ = std::min(h_, options_.maxStep);
    // End the step at tOut when it would pass it or stop within 10 % of a step short of
    // it: such a sliver of a step is needlessly hard for a film (a tiny dt makes the time
    // term dominate its Newton iteration).
    double h = h_;
    bool cut = false;
    if (t_ + 1.1 * h >= tOut) {
      h = tOut - t_;
      cut = true;
    }
    // A right-hand side that depends on the attempted step (OdeSystem::beginAttempt): f at
    // the start for this h, then the Jacobian there.
    const bool stepDependent = system_.beginAttempt(h);
    if (stepDependent && !evaluate(t_, y_, f0_)) {
      ++stats_.rejectedSteps;
      h_ = 0.25 * h;
      if (h_ < minStep)
        throw IntegrationError(fmt::format("ros2: right-hand side fails at t = {:.6g} for every step size", t_));
      continue;
    }
    if (jacobianAge_ < 0 || jacobianAge_ >= options_.jacobianReuse) {
      if (!computeJacobian(stepDependent ? t_ : t_ + h)) {
        if (stats_.jacobianEvaluations > 0) {
          // A W-method keeps its order with any matrix: carry on with the last Jacobian
          // (the columns refreshed before the failure included).
          jacobianAge_ = 0;
        } else {
          ++stats_.rejectedSteps;  // none yet: treated like a failed stage, a shorter step
          h_ = 0.25 * h;
          if (h_ < minStep)
            throw IntegrationError(fmt::format("ros2: Jacobian fails at t = {:.6g} for every step size", t_));
          continue;
        }
      }
    }
    w_ = -kGamma * h * jac_;
    w_.diagonal().array() += 1.0;
    lu_.compute(w_);
    k1_ = lu_.solve(f0_);
    yStage_ = y_ + h * k1_;
    bool ok = evaluate(t_ + h, yStage_, f2_);
    double errNorm = std::numeric_limits<double>::infinity();
    if (ok) {
      f2_ -= 2.0 * k1_;
      k2_ = lu_.solve(f2_);
      yNew_ = y_ + (1.5 * h) * k1_ + (0.5 * h) * k2_;
      err_ = (0.5 * h) * (k1_ + k2_);
      errNorm = errorNorm();
      ok = std::isfinite(errNorm);
    }
    if (ok && errNorm <= 1.0) {
      t_ = cut ? tOut : t_ + h;
      y_ = yNew_;
      rejectedInARow_ = 0;
      ++stats_.steps;
      stats_.lastStep = h;
      if (jacobianAge_ >= 0) ++jacobianAge_;
      f0Valid_ = false;
      system_.onAccepted(t_, {y_.data(), static_cast<size_t>(n_)}, h);
      const double factor = errNorm > 0 ? std::clamp(kSafety / std::sqrt(errNorm), kMinShrink, kMaxGrowth)
                                        : kMaxGrowth;
      // After a step cut at tOut keep the larger of the old proposal and the new one.
      h_ = cut ? std::max(h_, h * factor) : h * factor;
      if (stats_.steps >= options_.maxSteps)
        throw IntegrationError(fmt::format("ros2: more than {} steps before t = {:.6g}", options_.maxSteps, tOut));
    } else {
      ++stats_.rejectedSteps;
      const double factor = ok ? std::clamp(kSafety / std::sqrt(errNorm), kMinShrink, 1.0) : 0.25;
      h_ = h * factor;
      // A stale Jacobian may be why, but a W-method keeps its order with any matrix and a
      // single rejection is usually the step size's fault: refresh on the second rejection
      // in a row only (a refresh costs a film solve per bearing state; measured in README).
      if (++rejectedInARow_ >= 2 && jacobianAge_ > 0) jacobianAge_ = -1;
      if (h_ < minStep)
        throw IntegrationError(fmt::format("ros2: step size {:.3g} below the minimum at t = {:.6g}{}", h_, t_,
                                           ok ? "" : " (right-hand side fails)"));
    }
  }
}

}  // namespace rotorsim
