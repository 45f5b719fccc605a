#pragma once
// What the simulation thread hands the render thread for one video frame: plain, copied
// data (the render thread never touches solver state). The integrator fills `data` from
// the simulator's state at the frame instant (FramePlacement.h): the shown film's spec and
// result, the orbit traces and the waterfall so far, time, rotor and ring speeds, F_min,
// h_min and the model.
#include "render/FigureData.h"
#include "render/video/VideoFrame.h"

namespace rotorsim {

struct FrameSnapshot {
  DashboardData data;
  double startSpeed = 0, endSpeed = 0;  // the run-up's speed range [Hz], for the progress bar
  VideoFigure figure = VideoFigure::Dashboard;
};

}  // namespace rotorsim
