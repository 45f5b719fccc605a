#include "core/runup/RotorEquationOfMotion.h"

namespace rotorsim {

RotorEquationOfMotion::RotorEquationOfMotion(const RotorModel& model, double speed)
    : model_(model), speed_(speed), n_(model.dofCount), massFactor_(model.mass) {
  minvK_ = massFactor_.solve(model.stiffness);
  minvD_ = massFactor_.solve(model.damping + speed * model.gyroscopic);
  force_.resize(n_);
  acceleration_.resize(n_);
}

bool RotorEquationOfMotion::rhs(double t, std::span<const double> y, std::span<double> ydot) {
  const Eigen::Map<const Eigen::VectorXd> q(y.data(), n_), qdot(y.data() + n_, n_);
  force_ = model_.gravityForce;
  addUnbalanceForce(model_, speed_ * t, speed_, 0.0, force_);
  // q'' = M^-1 f - M^-1 K q - M^-1 (C + Omega G) q'; the solve reuses the factor of M.
  acceleration_ = massFactor_.solve(force_);
  acceleration_.noalias() -= minvK_ * q;
  acceleration_.noalias() -= minvD_ * qdot;
  for (int i = 0; i < n_; ++i) {
    ydot[i] = qdot[i];
    ydot[n_ + i] = acceleration_[i];
  }
  return true;
}

bool RotorEquationOfMotion::jacobian(double, std::span<const double>, std::span<const double>, std::span<double> J) {
  const int N = 2 * n_;
  Eigen::Map<Eigen::MatrixXd> jac(J.data(), N, N);
  jac.setZero();
  jac.topRightCorner(n_, n_).setIdentity();
  jac.bottomLeftCorner(n_, n_) = -minvK_;
  jac.bottomRightCorner(n_, n_) = -minvD_;
  return true;
}

Eigen::VectorXd RotorEquationOfMotion::staticDeflection() const {
  return model_.stiffness.partialPivLu().solve(model_.gravityForce);  // K is not symmetric with cross-coupled supports
}

}  // namespace rotorsim
