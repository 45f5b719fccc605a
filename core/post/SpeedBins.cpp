#include "core/post/SpeedBins.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace rotorsim {

SpeedBins binOverSpeed(std::span<const double> speed, std::span<const double> value, double width) {
  if (speed.size() != value.size()) throw std::invalid_argument("binOverSpeed: length mismatch");
  if (!(width > 0.0)) throw std::invalid_argument("binOverSpeed: bin width must be > 0");
  struct Acc {
    double max = -INFINITY, min = INFINITY, sum = 0.0, speedSum = 0.0;
    std::size_t n = 0;
  };
  std::map<long long, Acc> bins;  // ordered by speed; a run-up fills each bin once
  for (std::size_t k = 0; k < speed.size(); ++k) {
    if (!std::isfinite(speed[k]) || !std::isfinite(value[k])) continue;
    Acc& a = bins[static_cast<long long>(std::floor(speed[k] / width))];
    a.max = std::max(a.max, value[k]);
    a.min = std::min(a.min, value[k]);
    a.sum += value[k];
    a.speedSum += speed[k];
    ++a.n;
  }
  SpeedBins out;
  out.width = width;
  for (const auto& [key, a] : bins) {
    out.from.push_back(static_cast<double>(key) * width);
    out.to.push_back(static_cast<double>(key + 1) * width);
    out.max.push_back(a.max);
    out.min.push_back(a.min);
    out.mean.push_back(a.sum / static_cast<double>(a.n));
    out.count.push_back(a.n);
    out.speed.push_back(a.speedSum / static_cast<double>(a.n));
  }
  return out;
}

ChannelExtremum channelMinimum(std::span<const double> value, std::span<const double> time,
                               std::span<const double> speed) {
  if (value.size() != time.size() || value.size() != speed.size())
    throw std::invalid_argument("channelMinimum: length mismatch");
  ChannelExtremum e;
  for (std::size_t k = 0; k < value.size(); ++k) {
    if (!std::isfinite(value[k])) continue;
    if (!e.found || value[k] < e.value) {
      e.found = true;
      e.value = value[k];
      e.index = k;
      e.time = time[k];
      e.rotorSpeed = speed[k];
    }
  }
  return e;
}

std::vector<double> ratio(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) throw std::invalid_argument("ratio: length mismatch");
  std::vector<double> r(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) r[k] = a[k] / b[k];
  return r;
}

}  // namespace rotorsim
