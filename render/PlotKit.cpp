#include "render/PlotKit.h"

#include <algorithm>
#include <cmath>

namespace rotorsim {

namespace {

float maxLabelWidth(const FontSet& fonts, const Ticks& t, float pt) {
  float w = 0;
  for (const std::string& s : t.labels) w = std::max(w, fonts.measure(s, pt).width);
  return w;
}

}  // namespace

AxisMargins axisMargins(const FontSet& fonts, const Ticks& yTicks, bool hasTitle, const PlotStyle& style) {
  AxisMargins m;
  const float pad = fonts.pixels(style.padPt), tick = fonts.pixels(style.tickLengthPt);
  const float tickH = fonts.measure("0", style.tickPt).height, labelH = fonts.measure("Ag", style.labelPt).height;
  m.left = tick + pad + maxLabelWidth(fonts, yTicks, style.tickPt) + pad + labelH + pad;
  m.bottom = tick + pad + tickH + pad + labelH + pad;
  m.top = hasTitle ? fonts.measure("Ag", style.titlePt, true).height + 2 * pad : fonts.pixels(6);
  m.right = std::max(fonts.pixels(6), fonts.measure("00000", style.tickPt).width / 2);
  return m;
}

PixelRect innerArea(PixelRect outer, const AxisMargins& m, float extraRight) {
  return {std::round(outer.x0 + m.left), std::round(outer.y0 + m.top), std::round(outer.x1 - m.right - extraRight),
          std::round(outer.y1 - m.bottom)};
}

void drawAxes(Scene& scene, const FontSet& fonts, const Axes& axes, const Ticks& xTicks, const Ticks& yTicks,
              const std::string& xLabel, const std::string& yLabel, const PlotStyle& style) {
  const PixelRect& a = axes.area;
  scene.plotAreas.push_back({a, axes.xMin, axes.xMax, axes.yMin, axes.yMax, xLabel, yLabel});
  const float lw = std::max(1.0f, scene.px(style.axisLinePt));
  const float tick = scene.px(style.tickLengthPt), pad = scene.px(style.padPt);
  scene.canvas.strokeRect(a.x0, a.y0, a.x1, a.y1, lw, kBlack);
  const float tickH = fonts.measure("0", style.tickPt).height;
  for (std::size_t k = 0; k < xTicks.values.size(); ++k) {
    const float x = axes.px(xTicks.values[k]);
    if (x < a.x0 - 0.5f || x > a.x1 + 0.5f) continue;
    scene.canvas.fillRect(x - lw / 2, a.y1, x + lw / 2, a.y1 + tick, kBlack);
    scene.texts.push_back({x, a.y1 + tick + pad, xTicks.labels[k], style.tickPt, 0.5f, 0.0f});
  }
  float widest = 0;
  for (std::size_t k = 0; k < yTicks.values.size(); ++k) {
    const float y = axes.py(yTicks.values[k]);
    if (y < a.y0 - 0.5f || y > a.y1 + 0.5f) continue;
    scene.canvas.fillRect(a.x0 - tick, y - lw / 2, a.x0, y + lw / 2, kBlack);
    scene.texts.push_back({a.x0 - tick - pad, y, yTicks.labels[k], style.tickPt, 1.0f, 0.5f});
    widest = std::max(widest, fonts.measure(yTicks.labels[k], style.tickPt).width);
  }
  if (!xLabel.empty())
    scene.texts.push_back({(a.x0 + a.x1) / 2, a.y1 + tick + pad + tickH + pad, xLabel, style.labelPt, 0.5f, 0.0f});
  if (!yLabel.empty()) {
    TextItem t{a.x0 - tick - pad - widest - pad, (a.y0 + a.y1) / 2, yLabel, style.labelPt, 0.5f, 1.0f};
    t.vertical = true;
    scene.texts.push_back(t);
  }
}

void drawTitle(Scene& scene, const PixelRect& area, const std::string& title, const PlotStyle& style) {
  if (title.empty()) return;
  TextItem t{(area.x0 + area.x1) / 2, area.y0 - scene.px(style.padPt), title, style.titlePt, 0.5f, 1.0f};
  t.bold = true;
  scene.texts.push_back(t);
}

std::vector<std::vector<Point2>> clipPolyline(const std::vector<Point2>& pts, const PixelRect& r) {
  std::vector<std::vector<Point2>> pieces;
  std::vector<Point2> current;
  auto flush = [&] {
    if (current.size() > 1) pieces.push_back(current);
    current.clear();
  };
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const Point2 p = pts[k], q = pts[k + 1];
    const float dx = q.x - p.x, dy = q.y - p.y;
    float t0 = 0, t1 = 1;
    bool visible = true;
    const float ps[4] = {-dx, dx, -dy, dy};
    const float qs[4] = {p.x - r.x0, r.x1 - p.x, p.y - r.y0, r.y1 - p.y};
    for (int i = 0; i < 4 && visible; ++i) {
      if (ps[i] == 0) {
        if (qs[i] < 0) visible = false;
      } else {
        const float t = qs[i] / ps[i];
        if (ps[i] < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) visible = false;
      }
    }
    if (!visible) {
      flush();
      continue;
    }
    const Point2 a{p.x + t0 * dx, p.y + t0 * dy}, b{p.x + t1 * dx, p.y + t1 * dy};
    if (current.empty() || t0 > 0) {
      flush();
      current.push_back(a);
    }
    current.push_back(b);
    if (t1 < 1) flush();
  }
  flush();
  return pieces;
}

void drawSeries(Scene& scene, const Axes& axes, const std::vector<double>& x, const std::vector<double>& y,
                Rgba8 color, float widthPt, bool dashed) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<Point2> pts;
  pts.reserve(n);
  bool monotone = true;
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(x[k]) || !std::isfinite(y[k])) continue;
    pts.push_back({axes.px(x[k]), axes.py(y[k])});
    if (pts.size() > 1 && pts.back().x < pts[pts.size() - 2].x) monotone = false;
  }
  pts = monotone ? thinToPixelColumns(pts) : thinByDistance(pts, 0.5f);
  const float w = std::max(1.0f, scene.px(widthPt));
  for (const auto& piece : clipPolyline(pts, axes.area)) {
    if (dashed) scene.canvas.dashedPolyline(piece, w, color, 4 * w, 2.5f * w);
    else scene.canvas.polyline(piece, w, color);
  }
}

namespace {
struct LegendBox {
  float w, h, pad, lineLen, rowH;
};
LegendBox legendBox(const Scene& scene, const FontSet& fonts, const std::vector<LegendEntry>& entries,
                    const PlotStyle& style) {
  const float pad = scene.px(style.padPt), lineLen = scene.px(14), rowH = fonts.measure("Ag", style.tickPt).height;
  float textW = 0;
  for (const auto& e : entries) textW = std::max(textW, fonts.measure(e.label, style.tickPt).width);
  return {pad + lineLen + pad + textW + pad, pad + rowH * entries.size() + pad, pad, lineLen, rowH};
}

void drawLegendAt(Scene& scene, const std::vector<LegendEntry>& entries, const PlotStyle& style, const LegendBox& b,
                  float x0, float y0) {
  const float pad = b.pad, lineLen = b.lineLen, rowH = b.rowH, w = b.w, h = b.h;
  const float lw = std::max(1.0f, scene.px(style.axisLinePt));
  scene.canvas.fillRect(x0, y0, x0 + w, y0 + h, kWhite);
  scene.canvas.strokeRect(x0, y0, x0 + w, y0 + h, lw, {160, 160, 160, 255});
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const float yc = y0 + pad + rowH * (k + 0.5f);
    const float dw = std::max(1.0f, scene.px(style.dataLinePt));
    std::vector<Point2> seg{{x0 + pad, yc}, {x0 + pad + lineLen, yc}};
    if (entries[k].marker) scene.canvas.fillCircle({x0 + pad + lineLen / 2, yc}, scene.px(1.8f), entries[k].color);
    else if (entries[k].dashed) scene.canvas.dashedPolyline(seg, dw, entries[k].color, 4 * dw, 2.5f * dw);
    else scene.canvas.polyline(seg, dw, entries[k].color);
    scene.texts.push_back({x0 + 2 * pad + lineLen, yc, entries[k].label, style.tickPt, 0.0f, 0.5f});
  }
}
}  // namespace

void drawLegend(Scene& scene, const FontSet& fonts, const Axes& axes, const std::vector<LegendEntry>& entries,
                const PlotStyle& style, bool left) {
  if (entries.empty()) return;
  const LegendBox b = legendBox(scene, fonts, entries, style);
  const float x0 = left ? axes.area.x0 + 2 * b.pad : axes.area.x1 - 2 * b.pad - b.w, y0 = axes.area.y0 + 2 * b.pad;
  drawLegendAt(scene, entries, style, b, x0, y0);
}

void drawLegendAvoiding(Scene& scene, const FontSet& fonts, const Axes& axes, const std::vector<LegendEntry>& entries,
                        const PlotStyle& style, const std::vector<Point2>& data) {
  if (entries.empty()) return;
  const LegendBox b = legendBox(scene, fonts, entries, style);
  const float left = axes.area.x0 + 2 * b.pad, right = axes.area.x1 - 2 * b.pad - b.w;
  const float top = axes.area.y0 + 2 * b.pad, bottom = axes.area.y1 - 2 * b.pad - b.h;
  const Point2 corners[4] = {{right, top}, {left, top}, {right, bottom}, {left, bottom}};
  int best = 0;
  std::size_t fewest = static_cast<std::size_t>(-1);
  for (int c = 0; c < 4; ++c) {
    std::size_t covered = 0;
    for (const Point2& p : data)
      if (p.x >= corners[c].x && p.x <= corners[c].x + b.w && p.y >= corners[c].y && p.y <= corners[c].y + b.h)
        ++covered;
    if (covered < fewest) {
      fewest = covered;
      best = c;
    }
  }
  drawLegendAt(scene, entries, style, b, corners[best].x, corners[best].y);
}

namespace {
Ticks colorBarTicks(const ColorBarSpec& s) { return tightTicks(s.valueMin, s.valueMax, 5); }
}  // namespace

float colorBarWidth(const FontSet& fonts, const ColorBarSpec& spec, const PlotStyle& style) {
  const float pad = fonts.pixels(style.padPt);
  return fonts.pixels(kColorBarGapPt) + fonts.pixels(kColorBarWidthPt) + fonts.pixels(style.tickLengthPt) + pad +
         maxLabelWidth(fonts, colorBarTicks(spec), style.tickPt) + pad + fonts.measure("Ag", style.labelPt).height;
}

void drawColorBar(Scene& scene, const FontSet& fonts, PixelRect bar, const ColorBarSpec& spec,
                  const PlotStyle& style) {
  // The ramp: one row per table entry, drawn exactly (nearest sampling, one value per entry).
  FieldLayer ramp;
  ramp.rect = bar;
  ramp.columns = 1;
  ramp.rows = 256;
  for (int k = 0; k < 256; ++k) ramp.values.push_back((k + 0.5f) / 256.0f);
  ramp.smooth = false;
  ramp.map = spec.map;
  scene.fields.push_back(std::move(ramp));

  const float lw = std::max(1.0f, scene.px(style.axisLinePt)), tick = scene.px(style.tickLengthPt);
  const float pad = scene.px(style.padPt);
  scene.canvas.strokeRect(bar.x0, bar.y0, bar.x1, bar.y1, lw, kBlack);
  const Ticks t = colorBarTicks(spec);
  auto yOf = [&](double v) {
    return float(bar.y1 - (v - spec.valueMin) / (spec.valueMax - spec.valueMin) * bar.height());
  };
  float widest = 0;
  for (std::size_t k = 0; k < t.values.size(); ++k) {
    const float y = yOf(t.values[k]);
    scene.canvas.fillRect(bar.x1, y - lw / 2, bar.x1 + tick, y + lw / 2, kBlack);
    scene.texts.push_back({bar.x1 + tick + pad, y, t.labels[k], style.tickPt, 0.0f, 0.5f});
    widest = std::max(widest, fonts.measure(t.labels[k], style.tickPt).width);
  }
  // A long label on a short bar is set smaller to fit along it, down to 7 pt.
  float labelPt = style.labelPt;
  const float along = fonts.measure(spec.label, labelPt).width;
  if (along > bar.height()) labelPt = std::max(7.0f, labelPt * bar.height() / along);
  TextItem label{bar.x1 + tick + pad + widest + pad, (bar.y0 + bar.y1) / 2, spec.label, labelPt, 0.5f, 0.0f};
  label.vertical = true;
  scene.texts.push_back(label);
  // Data extremes: small marks on the left edge of the bar and the numbers above/below.
  const int decimals = spec.decimals >= 0 ? spec.decimals : t.decimals + 1;
  for (const double v : {spec.dataMin, spec.dataMax}) {
    const float y = std::clamp(yOf(v), bar.y0, bar.y1);
    const float s = scene.px(2.5f);
    scene.canvas.fillTriangle({bar.x0 - 0.2f * s, y}, {bar.x0 - 1.6f * s, y - s}, {bar.x0 - 1.6f * s, y + s}, kBlack);
  }
  // Left-aligned with the bar, so they reach right (into the margin), not over the plot.
  const float textX = bar.x0 - scene.px(2.5f);
  scene.texts.push_back({textX, bar.y0 - pad, "max " + formatTick(spec.dataMax, decimals), style.tickPt - 1, 0.0f, 1.0f});
  scene.texts.push_back({textX, bar.y1 + pad, "min " + formatTick(spec.dataMin, decimals), style.tickPt - 1, 0.0f, 0.0f});
}

}  // namespace rotorsim
