#pragma once
// One uniform piece of shaft: a solid or hollow circular section of one material.
// Plain data plus the section properties the Timoshenko element needs.
#include <cmath>
#include <numbers>

namespace rotorsim {

struct ShaftMaterial {
  double youngsModulus = 210e9;  // E [Pa]
  double poissonRatio = 0.3;     // nu [-]
  double density = 7850.0;       // rho [kg/m^3]
  double shearModulus() const { return youngsModulus / (2.0 * (1.0 + poissonRatio)); }
};

struct ShaftSection {
  double outerDiameter = 0.0;  // D [m]
  double boreDiameter = 0.0;   // d [m], 0 for a solid shaft
  ShaftMaterial material;

  double area() const {
    return std::numbers::pi / 4.0 * (outerDiameter * outerDiameter - boreDiameter * boreDiameter);
  }
  // Second moment of area about a diameter; the polar moment is twice this.
  double areaMoment() const {
    const double D2 = outerDiameter * outerDiameter, d2 = boreDiameter * boreDiameter;
    return std::numbers::pi / 64.0 * (D2 * D2 - d2 * d2);
  }
  // Cowper's shear coefficient for a hollow circular tube, G.R. Cowper, "The shear
  // coefficient in Timoshenko's beam theory", J. Appl. Mech. 33 (1966) 335, Table 1:
  // kappa = 6(1+nu)(1+m^2)^2 / ((7+6nu)(1+m^2)^2 + (20+12nu) m^2), m = d/D;
  // m = 0 gives the solid section's 6(1+nu)/(7+6nu).
  double shearCoefficient() const {
    const double nu = material.poissonRatio;
    const double m = outerDiameter > 0.0 ? boreDiameter / outerDiameter : 0.0;
    const double m2 = m * m, a = (1.0 + m2) * (1.0 + m2);
    return 6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2);
  }
};

}  // namespace rotorsim
