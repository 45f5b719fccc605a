#include "core/rotor/StructuralDamping.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorsim {

namespace {

std::vector<int> keptDofs(int n, const std::vector<int>& held) {
  std::vector<int> kept;
  for (int i = 0; i < n; ++i)
    if (std::find(held.begin(), held.end(), i) == held.end()) kept.push_back(i);
  return kept;
}

Eigen::MatrixXd pick(const Eigen::MatrixXd& A, const std::vector<int>& idx) {
  const int n = static_cast<int>(idx.size());
  Eigen::MatrixXd R(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) R(a, b) = A(idx[a], idx[b]);
  return R;
}

}  // namespace

RayleighCoefficients rayleighCoefficients(double ratio, double f1, double f2) {
  const double w1 = 2.0 * std::numbers::pi * f1, w2 = 2.0 * std::numbers::pi * f2;
  return {2.0 * ratio * w1 * w2 / (w1 + w2), 2.0 * ratio / (w1 + w2)};
}

std::vector<double> undampedFrequencies(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                        const std::vector<int>& heldDofs) {
  const std::vector<int> kept = keptDofs(static_cast<int>(M.rows()), heldDofs);
  if (kept.empty()) return {};
  const Eigen::MatrixXd Kr = pick(K, kept), Mr = pick(M, kept);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Kr + Kr.transpose()), Mr);
  std::vector<double> f;
  for (int i = 0; i < es.eigenvalues().size(); ++i)
    f.push_back(std::sqrt(std::max(0.0, es.eigenvalues()(i))) / (2.0 * std::numbers::pi));
  return f;
}

Eigen::MatrixXd modalDampingMatrix(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                   const std::vector<int>& heldDofs, double ratio) {
  const int n = static_cast<int>(M.rows());
  const std::vector<int> kept = keptDofs(n, heldDofs);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  if (kept.empty()) return C;
  const Eigen::MatrixXd Kr = pick(K, kept), Mr = pick(M, kept);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Mr);  // phi^T M phi = I
  const Eigen::VectorXd& lam = es.eigenvalues();
  const double lamMax = lam.maxCoeff();
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(kept.size(), kept.size());
  for (int i = 0; i < lam.size(); ++i) {
    if (lam(i) <= 1e-10 * lamMax) continue;  // rigid-body mode: no structural damping
    const Eigen::VectorXd phi = es.eigenvectors().col(i);
    S += 2.0 * ratio * std::sqrt(lam(i)) * phi * phi.transpose();
  }
  const Eigen::MatrixXd Cr = Mr * S * Mr;
  for (size_t a = 0; a < kept.size(); ++a)
    for (size_t b = 0; b < kept.size(); ++b) C(kept[a], kept[b]) = Cr(a, b);
  return C;
}

}  // namespace rotorsim
