#include "core/dynamics/RosenbrockWIntegrator.h"

#include "core/dynamics/RosenbrockStepControl.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace rotorsim {

namespace {
using namespace rosenbrock;  // ROS2's controller constants, error norm, first step, difference Jacobian
}  // namespace

RosenbrockWIntegrator::RosenbrockWIntegrator(OdeSystem& system, const IntegratorOptions& options,
                                             const RosenbrockWTableau& tableau)
    : system_(system), options_(options), tableau_(tableau) {
  n_ = system.dimension();
  const std::string who = tableau_.name + ": ";
  if (n_ <= 0) throw std::invalid_argument(who + "system dimension must be > 0");
  if (!(options.relativeTolerance > 0)) throw std::invalid_argument(who + "relative tolerance must be > 0");
  if (!options.absoluteTolerances.empty() && static_cast<int>(options.absoluteTolerances.size()) != n_)
    throw std::invalid_argument(who + "absoluteTolerances needs one entry per component");
  for (auto* v : {&y_, &f0_, &fStage_, &fJac_, &yStage_, &yNew_, &err_, &atol_, &rhs_}) v->setZero(n_);
  for (int i = 0; i < n_; ++i)
    atol_[i] = options.absoluteTolerances.empty() ? options.absoluteTolerance : options.absoluteTolerances[i];
  for (int i = 0; i < n_; ++i)
    if (!(atol_[i] > 0)) throw std::invalid_argument(who + "absolute tolerances must be > 0");
  u_.setZero(n_, tableau_.stages);
  jac_.setZero(n_, n_);
  w_.setZero(n_, n_);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n_);
}

void RosenbrockWIntegrator::initialize(double t0, std::span<const double> y0) {
  if (static_cast<int>(y0.size()) != n_) throw std::invalid_argument(tableau_.name + ": initial state has the wrong size");
  t_ = t0;
  for (int i = 0; i < n_; ++i) y_[i] = y0[i];
  h_ = 0.0;
  f0Valid_ = false;
  jacobianAge_ = -1;
  rejectedInARow_ = 0;
  stats_ = {};
}

void RosenbrockWIntegrator::restore(double t, std::span<const double> y, std::span<const double> controller) {
  initialize(t, y);
  if (!controller.empty()) h_ = controller[0];
}

bool RosenbrockWIntegrator::evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
  ++stats_.rhsEvaluations;
  const bool ok = system_.rhs(t, {y.data(), static_cast<size_t>(n_)}, {f.data(), static_cast<size_t>(n_)});
  if (ok && !f.allFinite()) return false;
  if (!ok) ++stats_.failedRhs;
  return ok;
}

bool RosenbrockWIntegrator::computeJacobian(double t) {
  // About (t_n + h, y_n), as ROS2 does: a film's f at t_n is a zero-length film step. The
  // system's own Jacobian first, without f: a run-up may take it from solves it already has.
  const size_t n = static_cast<size_t>(n_);
  if (system_.jacobian(t, {y_.data(), n}, {}, {jac_.data(), n * n})) {
    ++stats_.jacobianEvaluations;
    jacobianAge_ = 0;
    return jac_.allFinite();
  }
  if (!evaluate(t, y_, fJac_)) return false;
  const auto eval = [this](double tt, const Eigen::VectorXd& yy, Eigen::VectorXd& ff) { return evaluate(tt, yy, ff); };
  if (!forwardDifferenceJacobian(eval, t, y_, fJac_, atol_, options_.relativeTolerance, yStage_, fStage_, jac_))
    return false;
  ++stats_.jacobianEvaluations;
  jacobianAge_ = 0;
  return true;
}

double RosenbrockWIntegrator::errorNorm() const {
  return rosenbrock::errorNorm(err_, y_, yNew_, atol_, options_.relativeTolerance);
}

double RosenbrockWIntegrator::initialStep() {
  return options_.initialStep > 0 ? options_.initialStep
                                  : rosenbrock::initialStep(y_, f0_, atol_, options_.relativeTolerance);
}

bool RosenbrockWIntegrator::attemptStep(double h) {
  // W u_i = h gamma f_i + gamma sum_j c_ij u_j with W = I - gamma h J: Eq. 7.25 of the
  // tableau's header multiplied by h gamma, so that W is the matrix ROS2 factorises.
  const RosenbrockWTableau& tb = tableau_;
  const double g = tb.gamma;
  w_ = -g * h * jac_;
  w_.diagonal().array() += 1.0;
  lu_.compute(w_);
  for (int i = 0; i < tb.stages; ++i) {
    const Eigen::VectorXd* f = &f0_;
    if (i > 0) {
      yStage_ = y_;
      for (int j = 0; j < i; ++j)
        if (tb.aAt(i, j) != 0.0) yStage_.noalias() += tb.aAt(i, j) * u_.col(j);
      if (!evaluate(t_ + tb.stageTime[i] * h, yStage_, fStage_)) return false;
      f = &fStage_;
    }
    rhs_ = (h * g) * *f;
    for (int j = 0; j < i; ++j)
      if (tb.cAt(i, j) != 0.0) rhs_.noalias() += (g * tb.cAt(i, j)) * u_.col(j);
    u_.col(i) = lu_.solve(rhs_);
  }
  yNew_ = y_;
  err_.setZero();
  for (int i = 0; i < tb.stages; ++i) {
    yNew_.noalias() += tb.m[i] * u_.col(i);
    err_.noalias() += (tb.m[i] - tb.mHat[i]) * u_.col(i);
  }
  // The embedded solution's stability function does not vanish at infinity (RA34PW2:
  // R^(-inf) = -0.478, against 0 for the solution), so for a stiff component (h |lambda| >> 1)
  // the raw difference stays about half of that component's change however short the step:
  // a light ring in its films (lambda ~ -5e6 /s) then held the run-up at ~1 us steps. Filtered
  // by W^-1 (Shampine, ACM TOMS 8 (1982) 93; Hairer & Wanner II, Sect. IV.8, Eq. 8.20 for
  // RADAU5), it falls as 1/(h gamma |lambda|) there and is unchanged to O(h) where h |lambda| << 1.
  err_ = lu_.solve(err_);
  return true;
}

void RosenbrockWIntegrator::advanceTo(double tOut) {
  const std::string& who = tableau_.name;
  if (!(tOut > t_)) throw std::invalid_argument(who + ": output time must be after the current time");
  const double span = std::max(std::abs(tOut), 1.0);
  const double minStep = options_.minStep > 0 ? options_.minStep : 1e-14 * span;
  const double exponent = 1.0 / (tableau_.embeddedOrder + 1);
  while (t_ < tOut) {
    if (!f0Valid_) {
      if (!evaluate(t_, y_, f0_))
        throw IntegrationError(fmt::format("{}: right-hand side fails at the accepted state t = {:.6g}", who, t_));
      f0Valid_ = true;
    }
    if (h_ <= 0.0) h_ = initialStep();
    if (options_.maxStep > 0) h_ = std::min(h_, options_.maxStep);
    // End at tOut rather than stop a sliver short of it (as ROS2: a tiny film step is hard).
    double h = h_;
    bool cut = false;
    if (t_ + 1.1 * h >= tOut) {
      h = tOut - t_;
      cut = true;
    }
    const bool stepDependent = system_.beginAttempt(h);
    if (stepDependent && !evaluate(t_, y_, f0_)) {
      ++stats_.rejectedSteps;
      h_ = 0.25 * h;
      if (h_ < minStep)
        throw IntegrationError(fmt::format("{}: right-hand side fails at t = {:.6g} for every step size", who, t_));
      continue;
    }
    if (jacobianAge_ < 0 || jacobianAge_ >= options_.jacobianReuse) {
      if (!computeJacobian(stepDependent ? t_ : t_ + h)) {
        if (stats_.jacobianEvaluations > 0) {
          jacobianAge_ = 0;  // a W-method keeps its order with the last matrix
        } else {
          ++stats_.rejectedSteps;
          h_ = 0.25 * h;
          if (h_ < minStep)
            throw IntegrationError(fmt::format("{}: Jacobian fails at t = {:.6g} for every step size", who, t_));
          continue;
        }
      }
    }
    bool ok = attemptStep(h);
    double errNorm = std::numeric_limits<double>::infinity();
    if (ok) {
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
      const double factor =
          errNorm > 0 ? std::clamp(kSafety * std::pow(errNorm, -exponent), kMinShrink, kMaxGrowth) : kMaxGrowth;
      h_ = cut ? std::max(h_, h * factor) : h * factor;
      if (stats_.steps >= options_.maxSteps)
        throw IntegrationError(fmt::format("{}: more than {} steps before t = {:.6g}", who, options_.maxSteps, tOut));
    } else {
      ++stats_.rejectedSteps;
      const double factor = ok ? std::clamp(kSafety * std::pow(errNorm, -exponent), kMinShrink, 1.0) : 0.25;
      h_ = h * factor;
      if (++rejectedInARow_ >= 2 && jacobianAge_ > 0) jacobianAge_ = -1;
      if (h_ < minStep)
        throw IntegrationError(fmt::format("{}: step size {:.3g} below the minimum at t = {:.6g}{}", who, h_, t_,
                                           ok ? "" : " (right-hand side fails)"));
    }
  }
}

}  // namespace rotorsim
