#pragma once
// Where the frames of a run-up video sit in simulated time. Frames are placed by simulated
// time, not wall time, so the video is the same however fast the machine is.
//   --video-seconds S: the whole run-up lasts S seconds of video: N = round(fps * S) frames,
//                      dt_sim = duration / N;
//   --slowdown X:      one simulated second lasts X seconds of video: dt_sim = 1 / (fps * X),
//                      N = the whole frame intervals in the run (at least 1).
// Frame k shows the instant t_k = t0 + k * dt_sim (k = 0 .. N-1; multiplied, not summed, so
// no rounding drift): each frame stands for the interval [t_k, t_k + dt_sim), the video
// lasts N / fps seconds and every frame instant lies inside the run.
#include <vector>

namespace rotorsim {

struct FramePlacement {
  int fps = 30;               // [1/s]
  double videoSeconds = 20;   // [s] of video for the whole run; used when slowdown is 0
  double slowdown = 0;        // [s of video per s simulated]; > 0 overrides videoSeconds
};

struct FrameTimes {
  double start = 0;  // t0 [s]
  double step = 0;   // dt_sim [s]
  long count = 0;    // N
  double at(long k) const { return start + double(k) * step; }
  std::vector<double> instants() const;
};

// std::invalid_argument if fps < 1, duration <= 0, or neither videoSeconds nor slowdown
// is > 0 (the command line validates before this; see VideoOptions.h).
FrameTimes placeFrames(const FramePlacement& placement, double startTime, double duration);

}  // namespace rotorsim
