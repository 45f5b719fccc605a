#include "core/post/Eccentricity.h"

#include <cmath>
#include <stdexcept>

namespace rotorsim {

BearingEccentricity normalisedEccentricity(std::span<const double> sx, std::span<const double> sy,
                                           std::span<const double> rx, std::span<const double> ry,
                                           std::span<const double> ci, std::span<const double> ca) {
  const std::size_t n = sx.size();
  auto fits = [n](std::span<const double> c) { return c.size() == 1 || c.size() == n; };
  if (sy.size() != n || rx.size() != n || ry.size() != n || !fits(ci) || !fits(ca))
    throw std::invalid_argument("normalisedEccentricity: signals of different lengths");
  BearingEccentricity e;
  e.shaft.resize(n);
  e.ring.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double cik = ci.size() == 1 ? ci[0] : ci[k];
    const double cak = ca.size() == 1 ? ca[0] : ca[k];
    e.shaft[k] = std::hypot(sx[k] - rx[k], sy[k] - ry[k]) / cik;  // Eq. 17, first line
    e.ring[k] = std::hypot(rx[k], ry[k]) / cak;                   // Eq. 17, second line
  }
  return e;
}

}  // namespace rotorsim
