#pragma once
// One frame of a run-up video: the chosen figure above, the overlay bar (FrameOverlay.h)
// along the bottom. Laid out like the 1920 x 1080 dashboard at 144 dpi and scaled with the
// frame height, so a 1280 x 720 video shows the same picture at 96 dpi.
#include <string>

#include "render/FigureData.h"
#include "render/FontSet.h"
#include "render/Image.h"
#include "render/Renderer.h"
#include "render/Scene.h"

namespace rotorsim {

enum class VideoFigure { Dashboard, Field, Orbit };

// "dashboard", "field", "orbit".
const char* videoFigureName(VideoFigure figure);
bool parseVideoFigure(const std::string& name, VideoFigure& out);
std::string videoFigureNames();  // "dashboard, field, orbit"

struct VideoFrameSpec {
  int width = 1920, height = 1080;  // [px]
  VideoFigure figure = VideoFigure::Dashboard;
  double startSpeed = 0, endSpeed = 0;  // the run-up's speed range [Hz] (progress bar)
};

// 144 dpi at 1080 rows, in proportion otherwise.
double videoFrameDpi(int height);

// The scene (CPU only). Single-sampled with feathered edges: the multisample resolve alone
// would cost more than the frame at 1080p on llvmpipe (Scene.h).
Scene buildVideoFrameScene(const FontSet& fonts, const DashboardData& data, const VideoFrameSpec& spec);
// Renders into `out` (reused between frames).
void renderVideoFrame(Renderer& renderer, const DashboardData& data, const VideoFrameSpec& spec, Image& out);

}  // namespace rotorsim
