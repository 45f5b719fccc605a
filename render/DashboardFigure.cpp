#include "render/DashboardFigure.h"

#include <cmath>
#include <cstdio>

#include "render/FieldFigure.h"
#include "render/PlotFigures.h"
#include "render/SceneRegion.h"
#include "render/ThreeDFigures.h"

namespace rotorsim {

namespace {

std::string fixed(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// Current values as a two-column table; numbers right-aligned at a fixed column so the
// digits (DejaVu Sans has tabular figures) stay in place from frame to frame.
void drawValues(Scene& scene, const FontSet& fonts, PixelRect area, const DashboardData& d) {
  const PlotStyle style;
  const float pt = 11, row = fonts.measure("Ag", pt).height * 1.45f;
  std::vector<std::pair<std::string, std::string>> rows = {
      {"Time t", fixed("%8.4f s", d.time)},
      {"Rotor speed f", fixed("%7.1f Hz", d.rotorSpeed)},
  };
  for (std::size_t k = 0; k < d.ringSpeeds.size(); ++k)
    rows.push_back({"Ring speed, " + (k < d.ringNames.size() ? d.ringNames[k] : std::to_string(k)),
                    fixed("%7.1f Hz", d.ringSpeeds[k])});
  rows.push_back({"min F (all films)", fixed("%7.3f", d.minFraction)});
  rows.push_back({"min h (all films)", fixed("%7.2f \u00b5m", d.minGap * 1e6)});
  rows.push_back({"Cavitation model", d.model});
  // The box as tall as its rows.
  area.y1 = std::min(area.y1, area.y0 + scene.px(8) + row * (1.3f + float(rows.size())) + scene.px(6));
  scene.canvas.strokeRect(area.x0, area.y0, area.x1, area.y1, std::max(1.0f, scene.px(0.6f)), {170, 170, 170, 255});
  TextItem head{area.x0 + scene.px(8), area.y0 + scene.px(6), "Current state", style.titlePt + 1, 0, 0};
  head.bold = true;
  scene.texts.push_back(head);
  const float labelX = area.x0 + scene.px(8), valueX = area.x1 - scene.px(10);
  float y = area.y0 + scene.px(8) + row * 1.3f;
  for (const auto& [label, value] : rows) {
    scene.texts.push_back({labelX, y, label, pt, 0, 0});
    scene.texts.push_back({valueX, y, value, pt, 1, 0});
    y += row;
  }
}

}  // namespace

Scene buildDashboardScene(const FontSet& fonts, const DashboardData& d, const DashboardOptions& o) {
  Scene s;
  s.width = o.width;
  s.height = o.height;
  s.dpi = o.dpi;
  s.samples = o.multisample ? 4 : 1;
  s.canvas.feather = s.underlay.feather = o.multisample ? 0.0f : 1.0f;
  const float W = float(o.width), H = float(o.height);
  const float split = std::round(W * 0.60f), mid = std::round(H * 0.53f);
  FieldFigureOptions fo;
  fo.contourCount = 4;
  drawFieldPanels(s, fonts, {0, 0, split, mid}, d.filmSpec, d.film, fo);
  drawOrbitPlot(s, fonts, {split, 0, W, mid}, d.orbit);
  // Bottom row: the waterfall, the ring speed ratio over the eccentricities (both over the
  // run-up's speed axis), the current values.
  const float wf = std::round(W * 0.42f), plots = std::round(W * 0.72f), plotMid = std::round((mid + H) / 2);
  // A region of its own: late in a run-up its lines are most of the frame's triangles and a
  // slice arrives only every few frames, so the live renderer keeps its pixels meanwhile.
  const PixelRect waterfall{0, mid, wf, H};
  drawAsRegion(s, waterfall, [&](Scene& part) { drawWaterfall(part, fonts, waterfall, d.waterfall, "Waterfall so far"); });
  drawLinePlot(s, fonts, {wf + s.px(8), mid + s.px(6), plots, plotMid}, d.ringSpeedRatio);
  drawLinePlot(s, fonts, {wf + s.px(8), plotMid + s.px(4), plots, H}, d.eccentricity);
  drawValues(s, fonts, {plots + s.px(18), mid + s.px(24), W - s.px(16), H - s.px(16)}, d);
  return s;
}

void renderDashboard(Renderer& renderer, const DashboardData& d, const DashboardOptions& o, Image& out) {
  renderer.render(buildDashboardScene(renderer.fonts(o.dpi), d, o), out);
}

Figure renderDashboardFigure(Renderer& renderer, const DashboardData& d, const DashboardOptions& o) {
  Figure f;
  renderDashboard(renderer, d, o, f.image);
  f.metadata.dpi = o.dpi;
  f.metadata.text = {{"Figure", "dashboard"}, {"Time", fixed("%.6f s", d.time)},
                     {"RotorSpeed", fixed("%.3f Hz", d.rotorSpeed)}, {"Model", d.model}};
  return f;
}

}  // namespace rotorsim
