#include "core/rotor/CraigBamptonReduction.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotorsim {

ReducedRotor craigBamptonReduction(const RotorModel& model, const std::vector<int>& boundaryDofs, double cutoffHz) {
  const int n = model.dofCount;
  ReducedRotor r;
  r.boundaryDofs = boundaryDofs;
  std::vector<char> isBoundary(n, 0);
  for (int d : boundaryDofs) {
    if (d < 0 || d >= n || isBoundary[d]) throw std::invalid_argument("craig-bampton: bad or repeated boundary dof");
    isBoundary[d] = 1;
  }
  const int nb = static_cast<int>(boundaryDofs.size());
  if (!(cutoffHz > 0.0)) {
    r.transform = Eigen::MatrixXd::Identity(n, n);
    r.boundaryCoordinate = boundaryDofs;
  } else {
    std::vector<int> interior;
    for (int d = 0; d < n; ++d)
      if (!isBoundary[d]) interior.push_back(d);
    const int ni = static_cast<int>(interior.size());
    Eigen::MatrixXd Kii(ni, ni), Mii(ni, ni), Kib(ni, nb);
    for (int a = 0; a < ni; ++a) {
      for (int b = 0; b < ni; ++b) {
        Kii(a, b) = model.stiffness(interior[a], interior[b]);
        Mii(a, b) = model.mass(interior[a], interior[b]);
      }
      for (int b = 0; b < nb; ++b) Kib(a, b) = model.stiffness(interior[a], boundaryDofs[b]);
    }
    const Eigen::LDLT<Eigen::MatrixXd> kFactor(Kii);
    if (kFactor.info() != Eigen::Success || !kFactor.isPositive() ||
        kFactor.vectorD().cwiseAbs().minCoeff() < 1e-12 * kFactor.vectorD().cwiseAbs().maxCoeff())
      throw std::invalid_argument("craig-bampton: the interior is not held by the boundary dof (K_ii singular)");
    const Eigen::MatrixXd psi = -kFactor.solve(Kib);
    // Fixed-interface modes: K_ii phi = w^2 M_ii phi (both symmetric, M_ii positive definite).
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(Kii, Mii);
    if (eig.info() != Eigen::Success) throw std::invalid_argument("craig-bampton: eigenproblem failed");
    const double wCut = 2.0 * std::numbers::pi * cutoffHz;
    std::vector<int> kept;
    for (int k = 0; k < ni; ++k)
      if (eig.eigenvalues()[k] < wCut * wCut) kept.push_back(k);
    r.modeCount = static_cast<int>(kept.size());
    r.transform = Eigen::MatrixXd::Zero(n, nb + r.modeCount);
    for (int b = 0; b < nb; ++b) r.boundaryCoordinate.push_back(b);
    for (int b = 0; b < nb; ++b) {
      r.transform(boundaryDofs[b], b) = 1.0;
      for (int a = 0; a < ni; ++a) r.transform(interior[a], b) = psi(a, b);
    }
    for (int m = 0; m < r.modeCount; ++m) {
      Eigen::VectorXd phi = eig.eigenvectors().col(kept[m]);
      const Eigen::Index big = [&] { Eigen::Index i; phi.cwiseAbs().maxCoeff(&i); return i; }();
      phi /= phi[big];  // largest component +1: eta_m in metres (or radians) of that DOF
      for (int a = 0; a < ni; ++a) r.transform(interior[a], nb + m) = phi[a];
      r.modeFrequencies.push_back(std::sqrt(std::max(eig.eigenvalues()[kept[m]], 0.0)) / (2.0 * std::numbers::pi));
    }
  }
  const Eigen::MatrixXd& T = r.transform;
  r.mass = T.transpose() * model.mass * T;
  r.damping = T.transpose() * model.damping * T;
  r.stiffness = T.transpose() * model.stiffness * T;
  r.gyroscopic = T.transpose() * model.gyroscopic * T;
  r.gravityForce = T.transpose() * model.gravityForce;
  return r;
}

}  // namespace rotorsim
