#include "core/oil/ThermalClearance.h"

#include <fmt/format.h>

#include "core/InputError.h"

namespace rotorsim {

Clearances thermalClearances(const ClearanceSpec& s, const BearingTemperatures& T) {
  const double dShaft = T.shaft - s.referenceTemperature;
  const double dRing = T.ring - s.referenceTemperature;
  const double dHousing = T.housing - s.referenceTemperature;
  Clearances c;
  c.inner = s.innerClearance0 + s.ringBoreRadius() * s.alphaRing * dRing -
            s.shaftRadius * s.alphaShaft * dShaft;
  c.outer = s.outerClearance0 + s.housingBoreRadius() * s.alphaHousing * dHousing -
            s.ringOuterRadius * s.alphaRing * dRing;
  if (!(c.inner > 0.0 && c.outer > 0.0))
    throw InputError(fmt::format(
        "thermal expansion closes a clearance (c_i = {:.3g} m, c_a = {:.3g} m) at shaft {:.1f} K, "
        "ring {:.1f} K, housing {:.1f} K: check the temperature table and expansion coefficients",
        c.inner, c.outer, T.shaft, T.ring, T.housing));
  return c;
}

}  // namespace rotorsim
