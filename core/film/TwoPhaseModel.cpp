#include "core/film/TwoPhaseModel.h"

#include <algorithm>

namespace rotorsim {

namespace {
// Denominator constant of Eq. 11: (r0 + alpha_B) p0 T / T0 [Pa].
double gasTerm(const TwoPhaseParameters& q, double temperature) {
  return (q.referenceBubbleContent + q.bunsenCoefficient) * q.referencePressure * temperature /
         q.referenceTemperature;
}

LubricantFractionValue unsmoothed(const TwoPhaseParameters& q, double p, double T) {
  const double a = gasTerm(q, T);
  if (p <= 0.0) return {0.0, 1.0 / a};  // slope of Eq. 11 at p = 0, keeps Newton moving
  const double denom = a + (1.0 - q.bunsenCoefficient) * p;
  const double F = p / denom;
  if (F >= 1.0) return {1.0, 0.0};
  return {F, a / (denom * denom)};
}
}  // namespace

double transitionPressure(const TwoPhaseParameters& q, double temperature) {
  return gasTerm(q, temperature) / q.bunsenCoefficient;
}

LubricantFractionValue lubricantFraction(const TwoPhaseParameters& q, double p, double T) {
  const double band = q.smoothingBand;
  if (band <= 0.0) return unsmoothed(q, p, T);
  const double pTr = transitionPressure(q, T);
  const double p0 = pTr - band;
  if (p <= p0 || p >= pTr) {
    if (p >= pTr) return {1.0, 0.0};
    return unsmoothed(q, p, T);
  }
  // Cubic Hermite between (p0, F0, F0') and (p_tr, 1, 0).
  const LubricantFractionValue a = unsmoothed(q, p0, T);
  const double s = (p - p0) / band;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s;
  const double d00 = (6 * s * s - 6 * s) / band, d10 = (3 * s * s - 4 * s + 1);
  const double d01 = (-6 * s * s + 6 * s) / band;
  const double F = h00 * a.fraction + h10 * band * a.derivative + h01 * 1.0;
  const double dF = d00 * a.fraction + d10 * a.derivative + d01 * 1.0;
  return {std::clamp(F, 0.0, 1.0), std::max(dF, 0.0)};
}

double pressureRelatedLubricantFraction(const TwoPhaseParameters& q, double p, double T) {
  return 1.0 / (gasTerm(q, T) + (1.0 - q.bunsenCoefficient) * p);
}

}  // namespace rotorsim
