#pragma once
// One frame of the run-up video, 1920 x 1080 at 144 dpi (a 13.3-inch slide): the film
// field (p and F), the orbits, the waterfall so far on fixed axes, and the current values
// (time, rotor speed, ring speeds, F_min, h_min, model) printed with fixed widths so the
// digits do not move from frame to frame.
#include "render/Figure.h"
#include "render/FigureData.h"
#include "render/Renderer.h"
#include "render/Scene.h"

namespace rotorsim {

struct DashboardOptions {
  int width = 1920, height = 1080;  // [px]; video sizes must be even (yuv420)
  double dpi = 144;
  // Video frames: one sample per pixel with feathered lines (fast); true: 4x multisampling.
  bool multisample = false;
};

Scene buildDashboardScene(const FontSet& fonts, const DashboardData& data, const DashboardOptions& options);
// Renders into `out` (reused between frames).
void renderDashboard(Renderer& renderer, const DashboardData& data, const DashboardOptions& options, Image& out);
Figure renderDashboardFigure(Renderer& renderer, const DashboardData& data, const DashboardOptions& options = {});

}  // namespace rotorsim
