#include "render/NiceTicks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotorsim {

double niceNumber(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double f = x / std::pow(10.0, exponent);  // in [1, 10)
  double nf;
  if (round) nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  else nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  return nf * std::pow(10.0, exponent);
}

std::string formatTick(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;
  if (s[0] == '-') {
    // "-0.00" is zero: drop the sign; else use the typographic minus.
    if (s.find_first_not_of("-0.") == std::string::npos) return s.substr(1);
    return "\u2212" + s.substr(1);
  }
  return s;
}

namespace {

void fill(Ticks& t, double first, double last) {
  t.decimals = std::max(-int(std::floor(std::log10(t.step) + 1e-9)), 0);
  // Index-based (first + k * step) so no error accumulates along the axis.
  const double eps = 1e-9 * t.step;
  const long k0 = std::lround(std::ceil((first - eps) / t.step));
  const long k1 = std::lround(std::floor((last + eps) / t.step));
  for (long k = k0; k <= k1; ++k) {
    double v = double(k) * t.step;
    if (std::abs(v) < eps) v = 0.0;
    t.values.push_back(v);
    t.labels.push_back(formatTick(v, t.decimals));
  }
}

Ticks heckbert(double min, double max, int n, bool loose) {
  Ticks t;
  if (!(max > min)) {  // degenerate range: open it symmetrically
    const double half = min != 0 ? std::abs(min) * 0.5 : 0.5;
    min -= half;
    max += half;
  }
  const double range = niceNumber(max - min, false);
  t.step = niceNumber(range / std::max(n - 1, 1), true);
  if (loose) {
    t.axisMin = std::floor(min / t.step) * t.step;
    t.axisMax = std::ceil(max / t.step) * t.step;
  } else {
    t.axisMin = min;
    t.axisMax = max;
  }
  fill(t, t.axisMin, t.axisMax);
  return t;
}

}  // namespace

Ticks looseTicks(double min, double max, int targetCount) { return heckbert(min, max, targetCount, true); }
Ticks tightTicks(double min, double max, int targetCount) { return heckbert(min, max, targetCount, false); }

Ticks stepTicks(double min, double max, double step) {
  Ticks t;
  t.axisMin = min;
  t.axisMax = max;
  t.step = step;
  fill(t, min, max);
  return t;
}

}  // namespace rotorsim
