#pragma once
// The rotor linearised about its static equilibrium at one spin speed: shaft matrices plus
// the film bearings' stiffness and damping coefficients (and, for floating rings, the two
// translational DOF of each ring). Input of the modal analysis and of the frequency-domain
// unbalance response.
//
//     M q'' + D q' + K q = f,   D = C + Omega G + C_bearings,  K = K_shaft + K_bearings
#include <array>
#include <vector>

#include <Eigen/Dense>

#include "core/rotor/RotorModel.h"

namespace rotorsim {

// Linearised film forces at one station. For a plain bearing only the inner film acts:
// F_journal = -K_in e - C_in e', e = journal position (housing fixed). For a floating ring
// e = journal - ring for the inner film, which acts on the journal and, reversed, on the
// ring; the outer film acts on the ring with e = ring position.
struct FilmBearingCoefficients {
  int station = -1;  // index into RotorModel::bearings
  bool floatingRing = false;
  Eigen::Matrix2d innerStiffness = Eigen::Matrix2d::Zero();  // [N/m]
  Eigen::Matrix2d innerDamping = Eigen::Matrix2d::Zero();    // [N s/m]
  Eigen::Matrix2d outerStiffness = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d outerDamping = Eigen::Matrix2d::Zero();
  double ringMass = 0.0;   // [kg]
  double ringSpeed = 0.0;  // [rad/s] from the torque balance
  // Static equilibrium the coefficients belong to [m]: journal relative to the ring (or
  // housing), ring relative to the housing.
  double innerEccentricityX = 0.0, innerEccentricityY = 0.0;
  double ringEccentricityX = 0.0, ringEccentricityY = 0.0;
};

struct LinearRotorSystem {
  double speed = 0.0;      // Omega [rad/s]
  int shaftDofCount = 0;   // the first DOF are the RotorModel's
  int dofCount = 0;        // plus two per floating ring
  Eigen::MatrixXd mass, damping, stiffness;
  std::vector<std::array<int, 2>> translations;  // (x, y) DOF pairs of shaft nodes, for whirl
  std::vector<std::array<int, 2>> ringDofs;      // per bearing station, -1 if no ring
};

// Throws InputError if a plain or floating-ring station has no coefficients.
LinearRotorSystem linearRotorSystem(const RotorModel& model, double speed,
                                    const std::vector<FilmBearingCoefficients>& films = {});

}  // namespace rotorsim
