#include "core/post/SpectralPeak.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorsim {
namespace {
// Hann spectrum magnitude at offset d bins from the tone, normalised to 1 at d = 0.
double hannResponse(double d) {
  if (std::abs(d) < 1e-12) return 1.0;
  const double x = std::numbers::pi * d;
  return std::sin(x) / x / (1.0 - d * d);
}
}  // namespace

SpectralPeak hannPeak(const double* a, std::size_t bins, double f0, double df, std::size_t first,
                      std::size_t last) {
  SpectralPeak peak;
  if (bins == 0 || first > last || first >= bins) return peak;
  last = std::min(last, bins - 1);
  std::size_t kp = first;
  for (std::size_t k = first + 1; k <= last; ++k)
    if (a[k] > a[kp]) kp = k;
  peak.bin = kp;
  peak.found = a[kp] > 0.0;
  double d = 0.0;
  const double left = kp > 0 ? a[kp - 1] : 0.0;
  const double right = kp + 1 < bins ? a[kp + 1] : 0.0;
  if (a[kp] > 0.0) {
    if (right >= left) {
      const double r = right / a[kp];
      d = (2.0 * r - 1.0) / (r + 1.0);
    } else {
      const double r = left / a[kp];
      d = -(2.0 * r - 1.0) / (r + 1.0);
    }
    d = std::clamp(d, -0.5, 0.5);
  }
  peak.frequency = f0 + (static_cast<double>(kp) + d) * df;
  peak.amplitude = a[kp] / hannResponse(d);
  return peak;
}

}  // namespace rotorsim
