#pragma once
// The plot kit: axes with nice ticks outside, labels with units, titles, legends and
// colour bars, all in print units (points at the scene's dpi; docs/architecture.md#figures).
#include <string>
#include <vector>

#include "render/Colormap.h"
#include "render/FontSet.h"
#include "render/NiceTicks.h"
#include "render/Scene.h"

namespace rotorsim {

struct PlotStyle {
  float tickPt = 8, labelPt = 9, titlePt = 10;  // text sizes at print size
  float axisLinePt = 0.6f;   // frame and tick marks
  float tickLengthPt = 3.0f;
  float dataLinePt = 1.0f;
  float padPt = 3.0f;        // gap between a tick mark, its label and the axis label
};

inline constexpr Rgba8 kBlack{0, 0, 0, 255};
inline constexpr Rgba8 kWhite{255, 255, 255, 255};
inline constexpr Rgba8 kGrey{120, 120, 120, 255};

// Data -> pixel mapping of one plot area (linear; y up).
struct Axes {
  PixelRect area;
  double xMin = 0, xMax = 1, yMin = 0, yMax = 1;
  float px(double x) const { return float(area.x0 + (x - xMin) / (xMax - xMin) * area.width()); }
  float py(double y) const { return float(area.y1 - (y - yMin) / (yMax - yMin) * area.height()); }
};

// What a plot area needs around it for its tick labels, axis labels and title.
struct AxisMargins {
  float left = 0, right = 0, top = 0, bottom = 0;  // [px]
};
AxisMargins axisMargins(const FontSet& fonts, const Ticks& yTicks, bool hasTitle, const PlotStyle& style);
// The area inside `outer` once margins (and extra space on the right, e.g. a colour bar) are taken.
PixelRect innerArea(PixelRect outer, const AxisMargins& m, float extraRight = 0);

// Frame on four sides, ticks outside on the bottom and left, tick labels, axis labels.
void drawAxes(Scene& scene, const FontSet& fonts, const Axes& axes, const Ticks& xTicks, const Ticks& yTicks,
              const std::string& xLabel, const std::string& yLabel, const PlotStyle& style);
void drawTitle(Scene& scene, const PixelRect& area, const std::string& title, const PlotStyle& style);

// A data line clipped to the plot area and thinned to the pixel grid when x is monotone.
void drawSeries(Scene& scene, const Axes& axes, const std::vector<double>& x, const std::vector<double>& y,
                Rgba8 color, float widthPt, bool dashed = false);
// Clips a pixel-space polyline to a rectangle (Liang-Barsky per segment): visible pieces.
std::vector<std::vector<Point2>> clipPolyline(const std::vector<Point2>& points, const PixelRect& r);

struct LegendEntry {
  std::string label;
  Rgba8 color;
  bool dashed = false;
  bool marker = false;  // a dot (measurements) instead of a line
};
// A framed legend in the top-right (or top-left) corner inside the plot area.
void drawLegend(Scene& scene, const FontSet& fonts, const Axes& axes, const std::vector<LegendEntry>& entries,
                const PlotStyle& style, bool left = false);
// The same in whichever corner (top-right, top-left, bottom-right, bottom-left, in that order
// of preference) its frame covers the fewest of these data points [px], so that it hides no
// curve where a corner is free.
void drawLegendAvoiding(Scene& scene, const FontSet& fonts, const Axes& axes, const std::vector<LegendEntry>& entries,
                        const PlotStyle& style, const std::vector<Point2>& data);

// A vertical colour bar: the map from valueMin (bottom) to valueMax (top), ticks and
// label on the right, the data's minimum and maximum marked on the bar and printed.
struct ColorBarSpec {
  ColormapName map = ColormapName::Viridis;
  double valueMin = 0, valueMax = 1;
  double dataMin = 0, dataMax = 1;
  std::string label;     // with the unit, e.g. "Pressure p [MPa]"
  int decimals = -1;     // of the min/max numbers; -1 = from the ticks
};
// Gap between a plot's right edge and its colour bar [pt]: wide enough that the last x tick
// label (centred on the edge) clears the bar's min/max numbers.
inline constexpr float kColorBarGapPt = 14;
inline constexpr float kColorBarWidthPt = 7;
// Width the bar needs beside a plot: gap, bar, ticks, tick labels, the label.
float colorBarWidth(const FontSet& fonts, const ColorBarSpec& spec, const PlotStyle& style);
void drawColorBar(Scene& scene, const FontSet& fonts, PixelRect bar, const ColorBarSpec& spec, const PlotStyle& style);

}  // namespace rotorsim
