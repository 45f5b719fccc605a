#include "render/PlotFigures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/Palette.h"

namespace rotorsim {

namespace {

Scene sceneFor(const FontSet& fonts, const FigureSize& size) {
  Scene s;
  s.width = size.width();
  s.height = size.height();
  s.dpi = fonts.dpi();
  return s;
}

Rgba8 fade(Rgba8 c, float t) {  // t = 0: nearly white, 1: the colour itself
  const float k = 0.12f + 0.88f * t;
  auto m = [k](int v) { return std::uint8_t(std::lround(255 - (255 - v) * k)); };
  return {m(c.r), m(c.g), m(c.b), 255};
}

}  // namespace

void drawLinePlot(Scene& scene, const FontSet& fonts, PixelRect outer, const LinePlotData& d) {
  const PlotStyle style;
  double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300;
  for (const Series& s : d.series)
    for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) {
      xMin = std::min(xMin, s.x[k]);
      xMax = std::max(xMax, s.x[k]);
      yMin = std::min(yMin, s.y[k]);
      yMax = std::max(yMax, s.y[k]);
    }
  if (xMin > xMax) xMin = 0, xMax = 1, yMin = 0, yMax = 1;
  const Ticks xt = d.xMax > d.xMin ? tightTicks(d.xMin, d.xMax, 6) : looseTicks(xMin, xMax, 6);
  const Ticks yt = d.yMax > d.yMin ? tightTicks(d.yMin, d.yMax, 6) : looseTicks(yMin, yMax, 6);
  const AxisMargins m = axisMargins(fonts, yt, !d.title.empty(), style);
  Axes axes{innerArea(outer, m), xt.axisMin, xt.axisMax, yt.axisMin, yt.axisMax};
  if (d.markX >= axes.xMin && d.markX <= axes.xMax)
    scene.canvas.fillRect(axes.px(d.markX) - scene.px(0.4f), axes.area.y0, axes.px(d.markX) + scene.px(0.4f),
                          axes.area.y1, {190, 190, 190, 255});
  std::vector<LegendEntry> legend;
  int k = 0;
  for (const Series& s : d.series) {
    const Rgba8 c = s.model.empty() ? seriesColor(k++) : modelColor(s.model);
    if (s.model == "measurement") {
      // Measurements as points, not a line.
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
        const Point2 p{axes.px(s.x[i]), axes.py(s.y[i])};
        if (p.x >= axes.area.x0 && p.x <= axes.area.x1 && p.y >= axes.area.y0 && p.y <= axes.area.y1)
          scene.canvas.fillCircle(p, scene.px(1.8f), c);
      }
    } else {
      drawSeries(scene, axes, s.x, s.y, c, style.dataLinePt, s.dashed);
    }
    legend.push_back({s.name, c, s.dashed, s.model == "measurement"});
  }
  drawAxes(scene, fonts, axes, xt, yt, d.xLabel, d.yLabel, style);
  drawTitle(scene, axes.area, d.title, style);
  // A figure's legend goes where it hides no curve. An animation frame (fixed axes) keeps it
  // top right: a legend that moved as the curves grow would jump about in the video.
  if (d.xMax > d.xMin) {
    drawLegend(scene, fonts, axes, legend, style);
    return;
  }
  std::vector<Point2> data;
  for (const Series& s : d.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) data.push_back({axes.px(s.x[i]), axes.py(s.y[i])});
  drawLegendAvoiding(scene, fonts, axes, legend, style, data);
}

Figure renderLinePlotFigure(Renderer& renderer, const LinePlotData& d, const FigureSize& size,
                            const std::string& figureName) {
  const FontSet& fonts = renderer.fonts(size.dpi);
  Scene s = sceneFor(fonts, size);
  drawLinePlot(s, fonts, {0, 0, float(s.width), float(s.height)}, d);
  Figure f{renderer.render(s), {size.dpi, {{"Figure", figureName}, {"Title", d.title}}}};
  std::string names;
  for (const Series& series : d.series) names += (names.empty() ? "" : "; ") + series.name;
  f.metadata.text.push_back({"Series", names});
  return f;
}

void drawOrbitPlot(Scene& scene, const FontSet& fonts, PixelRect outer, const OrbitData& d) {
  const PlotStyle style;
  const Ticks t = stepTicks(-1, 1, 0.5);
  const AxisMargins m = axisMargins(fonts, t, !d.title.empty(), style);
  PixelRect a = innerArea(outer, m);
  // Equal scales: the largest square that fits, centred.
  const float side = std::min(a.width(), a.height());
  const float cx = (a.x0 + a.x1) / 2, cy = (a.y0 + a.y1) / 2;
  a = {std::round(cx - side / 2), std::round(cy - side / 2), std::round(cx + side / 2), std::round(cy + side / 2)};
  const double range = 1.15;
  Axes axes{a, -range, range, -range, range};
  Ticks tx = t, ty = t;
  tx.axisMin = ty.axisMin = -range;
  tx.axisMax = ty.axisMax = range;

  const Point2 centre{axes.px(0), axes.py(0)};
  const float radius = axes.px(1) - axes.px(0);
  scene.canvas.fillRect(centre.x - scene.px(2), centre.y - scene.px(0.3f), centre.x + scene.px(2),
                        centre.y + scene.px(0.3f), kGrey);
  scene.canvas.fillRect(centre.x - scene.px(0.3f), centre.y - scene.px(2), centre.x + scene.px(0.3f),
                        centre.y + scene.px(2), kGrey);
  scene.canvas.circle(centre, radius, std::max(1.0f, scene.px(0.8f)), kGrey);
  TextItem clearance{axes.px(std::cos(M_PI / 4) * 1.0) + scene.px(2), axes.py(-std::sin(M_PI / 4)) + scene.px(2),
                     "clearance", style.tickPt - 1, 0.0f, 0.0f, false, false, kGrey};
  scene.texts.push_back(clearance);

  // Sense of rotation: an arc with an arrowhead outside the circle, top right.
  {
    const float r = radius * 1.07f, w = std::max(1.0f, scene.px(1.1f));
    const double sense = d.rotationSense >= 0 ? 1 : -1, a0 = 0.6 * M_PI, a1 = 0.85 * M_PI;
    std::vector<Point2> arc;
    for (int k = 0; k <= 16; ++k) {
      const double ang = sense > 0 ? a0 + (a1 - a0) * k / 16 : a1 - (a1 - a0) * k / 16;
      arc.push_back({float(centre.x + r * std::cos(ang)), float(centre.y - r * std::sin(ang))});
    }
    scene.canvas.polyline(arc, w, kBlack);
    const Point2 tip = arc.back(), prev = arc[arc.size() - 3];
    const float dx = tip.x - prev.x, dy = tip.y - prev.y, len = std::hypot(dx, dy), s = scene.px(4.5f);
    const Point2 u{dx / len, dy / len}, n{-u.y, u.x};
    scene.canvas.fillTriangle({tip.x + u.x * s, tip.y + u.y * s}, {tip.x - n.x * s * 0.6f, tip.y - n.y * s * 0.6f},
                              {tip.x + n.x * s * 0.6f, tip.y + n.y * s * 0.6f}, kBlack);
    scene.texts.push_back({float(centre.x + r * 1.05f * std::cos(0.72 * M_PI)),
                           float(centre.y - r * 1.05f * std::sin(0.72 * M_PI)), "rotation", style.tickPt - 1, 1.0f,
                           1.0f});
  }

  std::vector<LegendEntry> legend;
  int k = 0;
  for (const OrbitTrace& tr : d.traces) {
    const Rgba8 c = tr.model.empty() ? seriesColor(k) : (k == 0 ? modelColor(tr.model) : seriesColor(k));
    ++k;
    const std::size_t n = std::min(tr.x.size(), tr.y.size());
    if (n < 2) continue;
    std::vector<Point2> pts(n);
    std::vector<Rgba8> cols(n);
    for (std::size_t i = 0; i < n; ++i) {
      pts[i] = {axes.px(tr.x[i]), axes.py(tr.y[i])};
      cols[i] = fade(c, float(i) / float(n - 1));
    }
    scene.canvas.polyline(pts, cols, std::max(1.0f, scene.px(style.dataLinePt * 0.8f)));
    scene.canvas.fillCircle(pts.back(), scene.px(2.2f), c);
    scene.canvas.circle(pts.back(), scene.px(2.2f), std::max(1.0f, scene.px(0.5f)), kBlack);
    legend.push_back({tr.name, c});
  }
  drawAxes(scene, fonts, axes, tx, ty, "x / c [\u2212]", "y / c [\u2212]", style);
  drawTitle(scene, axes.area, d.title, style);
  // The legend sits outside the circle's corner; a caption says the trace fades to its start.
  drawLegend(scene, fonts, axes, legend, style);
  scene.texts.push_back({axes.area.x0 + scene.px(4), axes.area.y1 - scene.px(3), "faded: older, dot: now",
                         style.tickPt - 1, 0.0f, 1.0f, false, false, kGrey});
}

Figure renderOrbitFigure(Renderer& renderer, const OrbitData& d, const FigureSize& size) {
  const FontSet& fonts = renderer.fonts(size.dpi);
  Scene s = sceneFor(fonts, size);
  drawOrbitPlot(s, fonts, {0, 0, float(s.width), float(s.height)}, d);
  return {renderer.render(s), {size.dpi, {{"Figure", "orbit"}, {"Title", d.title}}}};
}

void checkSpectrum(const SpectrumMap& d) {
  if (d.speed.empty() || d.frequency.size() < 2 || d.amplitude.size() != d.speed.size() * d.frequency.size())
    throw std::invalid_argument("spectrum: amplitude has " + std::to_string(d.amplitude.size()) + " values, " +
                                std::to_string(d.speed.size()) + " slices x " + std::to_string(d.frequency.size()) +
                                " bins expected (>= 1 slice, >= 2 bins)");
}

SpectrumRange spectrumRange(const SpectrumMap& d) {
  double sMin = d.speedMax > d.speedMin ? d.speedMin : d.speed.front();
  double sMax = d.speedMax > d.speedMin ? d.speedMax : d.speed.back();
  if (!(sMax - sMin > 1e-9 * std::max(1.0, std::abs(sMax)))) {  // constant speed: open the axis
    const double half = std::max(1.0, 0.05 * std::abs(sMin));
    sMin -= half;
    sMax += half;
  }
  const double fMin = d.frequency.front() < 0 ? d.frequency.front() : 0.0;
  const double fMax = d.frequencyMax > 0 ? d.frequencyMax : d.frequency.back();
  return {sMin, sMax, fMin, fMax};
}

void drawSpectrogram(Scene& scene, const FontSet& fonts, PixelRect outer, const SpectrumMap& d,
                     const std::string& title) {
  checkSpectrum(d);
  const PlotStyle style;
  const std::size_t nS = d.speed.size(), nF = d.frequency.size();
  const SpectrumRange range = spectrumRange(d);
  const double sMin = range.speedMin, sMax = range.speedMax;
  const double fMin = range.frequencyMin, fMax = range.frequencyMax;
  const Ticks xt = tightTicks(sMin, sMax, 6), yt = tightTicks(fMin, fMax, 6);

  std::vector<float> values(nS * nF);
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double a = d.logAmplitude ? std::log10(std::max(d.amplitude[k], 1e-12)) : d.amplitude[k];
    values[k] = float(a);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  ColorBarSpec bar;
  bar.dataMin = lo;
  bar.dataMax = hi;
  bar.valueMin = d.logAmplitude ? lo : 0.0;
  // A shared maximum (two models side by side, the video's fixed scale) tops the colour scale,
  // so one colour is one amplitude in every panel; the bar still names this panel's data range.
  const double top = d.amplitudeMax > 0 ? (d.logAmplitude ? std::log10(d.amplitudeMax) : d.amplitudeMax) : hi;
  bar.valueMax = top > bar.valueMin ? top : bar.valueMin + 1;
  bar.label = d.logAmplitude ? "log\u2081\u2080 " + d.amplitudeLabel : d.amplitudeLabel;
  const AxisMargins m = axisMargins(fonts, yt, !title.empty(), style);
  const float barW = colorBarWidth(fonts, bar, style);
  Axes axes{innerArea(outer, m, barW), sMin, sMax, fMin, fMax};
  // Spectrum slices as texture columns (speed along x), bins as rows (frequency up).
  // Slices are taken as evenly spaced in speed; the texture spans the first to last slice.
  FieldLayer f;
  double ds = nS > 1 ? (d.speed.back() - d.speed.front()) / (nS - 1) : 0.0;
  if (!(ds > 0)) ds = sMax - sMin;  // one speed: a single column across the axis
  const double df = (d.frequency.back() - d.frequency.front()) / (nF - 1);
  f.rect = {axes.px(d.speed.front() - ds / 2), axes.py(d.frequency.back() + df / 2),
            axes.px(d.speed.back() + ds / 2), axes.py(d.frequency.front() - df / 2)};
  f.columns = int(nS);
  f.rows = int(nF);
  f.values.resize(nS * nF);
  for (std::size_t s = 0; s < nS; ++s)
    for (std::size_t b = 0; b < nF; ++b) f.values[b * nS + s] = values[s * nF + b];
  f.valueMin = float(bar.valueMin);
  f.valueMax = float(bar.valueMax);
  f.smooth = true;
  // Only what lies inside the axes (bins above the shown frequency, the outer half slices).
  f.clipToRect(axes.area);
  const int fieldIndex = int(scene.fields.size());
  scene.fields.push_back(std::move(f));

  // Order lines f = n x rotor speed: white dashes on a dark halo, labelled at their upper end.
  for (const auto& [order, name] : {std::pair{1.0, "1X"}, std::pair{0.5, "0.5X"}}) {
    const std::vector<double> xs{sMin, sMax}, ys{order * sMin, order * sMax};
    drawSeries(scene, axes, xs, ys, {40, 40, 40, 255}, 1.6f);
    drawSeries(scene, axes, xs, ys, kWhite, 0.8f, true);
    const double endX = std::min(sMax, fMax / order);
    scene.texts.push_back({axes.px(endX) - scene.px(3), axes.py(order * endX) - scene.px(2), name, style.tickPt,
                           1.0f, 1.0f, false, false, kWhite});
  }
  drawAxes(scene, fonts, axes, xt, yt, "Rotor speed f [Hz]",
           fMin < 0 ? "Frequency [Hz] (< 0: backward whirl)" : "Frequency [Hz]", style);
  scene.plotAreas.back().field = fieldIndex;
  scene.plotAreas.back().valueLabel = bar.label;
  drawTitle(scene, axes.area, title, style);
  const float bx = std::round(axes.area.x1 + scene.px(kColorBarGapPt));
  drawColorBar(scene, fonts, {bx, axes.area.y0, std::round(bx + scene.px(kColorBarWidthPt)), axes.area.y1}, bar, style);
}

Figure renderSpectrogramFigure(Renderer& renderer, const SpectrumMap& d, const FigureSize& size) {
  const FontSet& fonts = renderer.fonts(size.dpi);
  Scene s = sceneFor(fonts, size);
  drawSpectrogram(s, fonts, {0, 0, float(s.width), float(s.height)}, d, "Spectrogram of the run-up");
  return {renderer.render(s), {size.dpi, {{"Figure", "spectrogram"},
                                          {"Parameters", std::to_string(d.speed.size()) + " slices x " +
                                                             std::to_string(d.frequency.size()) + " bins"}}}};
}

}  // namespace rotorsim
