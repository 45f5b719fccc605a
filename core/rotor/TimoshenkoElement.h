#pragma once
// Rotating Timoshenko beam element with two nodes and four lateral DOF per node,
// ordered (x, y, theta_x, theta_y) at node 1 then node 2. The shaft axis is z; spin is
// about +z. Slopes: dx/dz = theta_y, dy/dz = -theta_x (right-handed small rotations).
//
// Shape functions: the interdependent interpolation of the Timoshenko beam (cubic
// deflection, quadratic rotation, both depending on the shear parameter
// Phi = 12 E I / (kappa G A L^2)), e.g. Friswell, Penny, Garvey & Lees, "Dynamics of
// Rotating Machines" (2010), Sect. 5.4.3. They reproduce the exact static Timoshenko
// solution, so the stiffness matrix is exact. Matrices are integrated by 4-point
// Gauss-Legendre quadrature, exact for these polynomials (degree <= 6).
#include <Eigen/Dense>

#include "core/rotor/ShaftSection.h"

namespace rotorsim {

struct TimoshenkoElementMatrices {
  Eigen::Matrix<double, 8, 8> mass;        // translational + rotary inertia [kg, kg m, kg m^2]
  Eigen::Matrix<double, 8, 8> stiffness;   // bending + shear
  Eigen::Matrix<double, 8, 8> gyroscopic;  // per unit spin speed Omega (skew-symmetric)
};

struct TimoshenkoElement {
  double length = 0.0;  // [m]
  ShaftSection section;
  // Shear parameter Phi; 0 recovers the Euler-Bernoulli (Hermite) element.
  double shearParameter() const;
  TimoshenkoElementMatrices matrices() const;
};

}  // namespace rotorsim
