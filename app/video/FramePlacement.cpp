#include "app/video/FramePlacement.h"

#include <cmath>
#include <stdexcept>

namespace rotorsim {

std::vector<double> FrameTimes::instants() const {
  std::vector<double> t(count);
  for (long k = 0; k < count; ++k) t[k] = at(k);
  return t;
}

FrameTimes placeFrames(const FramePlacement& p, double startTime, double duration) {
  if (p.fps < 1) throw std::invalid_argument("placeFrames: fps must be >= 1");
  if (!(duration > 0)) throw std::invalid_argument("placeFrames: the run's duration must be > 0");
  FrameTimes f;
  f.start = startTime;
  if (p.slowdown > 0) {
    f.step = 1.0 / (p.fps * p.slowdown);
    // Whole intervals; the relative slack keeps an exact multiple (5 s at 1/120 s) from
    // losing its last frame to rounding in the division.
    f.count = std::max(1L, long(std::floor(duration / f.step * (1 + 1e-12))));
  } else if (p.videoSeconds > 0) {
    f.count = std::max(1L, std::lround(p.fps * p.videoSeconds));
    f.step = duration / double(f.count);
  } else {
    throw std::invalid_argument("placeFrames: videoSeconds or slowdown must be > 0");
  }
  return f;
}

}  // namespace rotorsim
