#pragma once
// Structural damping of the shaft: Rayleigh (proportional) or modal. See RotorSpec.h for
// which modes the damping is fitted to.
#include <vector>

#include <Eigen/Dense>

namespace rotorsim {

struct RayleighCoefficients {
  double alpha = 0.0;  // [1/s]  C = alpha M + beta K
  double beta = 0.0;   // [s]
};

// zeta(w) = alpha/(2w) + beta w/2 equal to `ratio` at f1 and f2 [Hz] (e.g. Chopra,
// "Dynamics of Structures", Sect. 11.4): alpha = 2 zeta w1 w2/(w1 + w2), beta = 2 zeta/(w1 + w2).
RayleighCoefficients rayleighCoefficients(double ratio, double f1, double f2);

// Undamped natural frequencies [Hz], ascending, of (K - w^2 M) q = 0 with the listed DOF held.
std::vector<double> undampedFrequencies(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                        const std::vector<int>& heldDofs);

// C = M (sum_i 2 zeta w_i phi_i phi_i^T) M over the flexible mass-normalised modes of
// (K, M) with heldDofs removed; rigid-body modes (w ~ 0) get no damping. Held DOF get zero
// rows and columns. Returned at the full size of M.
Eigen::MatrixXd modalDampingMatrix(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                   const std::vector<int>& heldDofs, double ratio);

}  // namespace rotorsim
