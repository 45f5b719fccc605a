#pragma once
// Craig-Bampton reduction of the shaft for the run-up (R. R. Craig, M. C. C. Bampton,
// "Coupling of substructures for dynamic analyses", AIAA J. 6 (1968) 1313):
//     q = T eta,   T = [[I, 0], [Psi, Phi]],   Psi = -K_ii^-1 K_ib
// The boundary DOF (the journals' x, y at the film bearings, where the nonlinear film forces
// act) are kept as physical coordinates; the interior moves with the static constraint
// modes Psi plus the fixed-interface normal modes Phi below a cut-off frequency. Why: the
// full 84-DOF model makes the implicit integrator's dense linear algebra cost more than the
// films (an LU of 180 states per step); the reduced one has ~30 states. The constraint modes
// make the static response to boundary forces exact, so what truncation leaves out is only
// the interior's dynamics above the cut-off (tested against the full model's modes).
//
// Each mode is scaled to a largest component of 1, so every coordinate of eta is a length
// [m] of the same size as the motion it stands for (one set of error tolerances fits all).
#include <vector>

#include <Eigen/Dense>

#include "core/rotor/RotorModel.h"

namespace rotorsim {

struct ReducedRotor {
  std::vector<int> boundaryDofs;  // full-model DOF kept as physical coordinates
  std::vector<int> boundaryCoordinate;  // their index in eta (b with a reduction, the DOF itself without)
  int modeCount = 0;              // fixed-interface modes kept, eta_nb .. eta_nb+modeCount-1
  std::vector<double> modeFrequencies;  // their undamped frequencies [Hz]
  Eigen::MatrixXd transform;      // T, q = T eta   [n_full x n_reduced]
  Eigen::MatrixXd mass, damping, stiffness, gyroscopic;  // T^t X T
  Eigen::VectorXd gravityForce;   // T^t f_gravity
  int size() const { return static_cast<int>(transform.cols()); }
};

// Keeps every fixed-interface mode below cutoffHz. cutoffHz <= 0: no reduction (T = I,
// boundary DOF not reordered), e.g. for supports with cross-coupled (non-symmetric)
// stiffness, where the symmetric eigenproblem does not apply. Throws std::invalid_argument
// if a boundary DOF is out of range or K_ii is singular (a rigid-body motion left free
// with the boundary held).
ReducedRotor craigBamptonReduction(const RotorModel& model, const std::vector<int>& boundaryDofs, double cutoffHz);

}  // namespace rotorsim
