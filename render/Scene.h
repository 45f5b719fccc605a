#pragma once
// Everything one picture shows, as plain data: figures build a Scene (CPU only, testable
// without GL) and the Renderer draws it. Layers, bottom to top:
//   regions (each a canvas and text of its own, clipped to its rectangle), underlay canvas,
//   lit surfaces (depth-tested), colour-mapped fields, canvas, text.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "render/Canvas.h"
#include "render/Colormap.h"
#include "render/Image.h"

namespace rotorsim {

struct PixelRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [px], y down
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

// A scalar field on a regular grid, drawn over `rect` through a colour map.
struct FieldLayer {
  PixelRect rect;
  int columns = 0, rows = 0;   // columns along x, rows along y from the bottom edge up
  std::vector<float> values;   // row-major: values[row * columns + column]
  float valueMin = 0, valueMax = 1;  // the colour map's range
  ColormapName map = ColormapName::Viridis;
  bool smooth = true;          // bilinear between cell centres, else one colour per cell
  bool periodicColumns = false;  // interpolate across the left/right edge (phi is periodic)
  // The part of the texture the rectangle shows (s along x, t from the bottom edge up);
  // clipToRect() narrows it together with the rectangle.
  float texS0 = 0, texS1 = 1, texT0 = 0, texT1 = 1;

  // Shrinks the rectangle to `clip`, keeping every value where it was.
  void clipToRect(const PixelRect& clip) {
    const PixelRect r = rect;
    const float x0 = std::max(r.x0, clip.x0), x1 = std::min(r.x1, clip.x1);
    const float y0 = std::max(r.y0, clip.y0), y1 = std::min(r.y1, clip.y1);
    auto lerp = [](float a, float b, float u) { return a + (b - a) * u; };
    const float s0 = texS0, s1 = texS1, t0 = texT0, t1 = texT1;
    texS0 = lerp(s0, s1, (x0 - r.x0) / r.width());
    texS1 = lerp(s0, s1, (x1 - r.x0) / r.width());
    texT0 = lerp(t0, t1, (r.y1 - y1) / r.height());  // t grows upwards, y downwards
    texT1 = lerp(t0, t1, (r.y1 - y0) / r.height());
    rect = {x0, y0, x1, y1};
  }
};

// A triangle mesh lit by one directional light (shaders/surface.*.glsl).
struct SurfaceLayer {
  PixelRect viewport;  // where the 3D view is drawn
  std::vector<float> positions;  // x, y, z per vertex, world units
  std::vector<float> normals;    // per vertex
  std::vector<float> values;     // colour-map value per vertex
  std::vector<unsigned> indices; // triangles
  std::array<float, 16> viewProjection{};  // column-major
  std::array<float, 3> eye{}, light{};     // eye position, unit vector towards the light
  float valueMin = 0, valueMax = 1;
  ColormapName map = ColormapName::Viridis;
  // For read-outs: each vertex's data coordinates along the two floor axes and their labels
  // (with units), and what `values` are.
  std::vector<float> dataX, dataY;
  std::string xLabel, yLabel, valueLabel;
};

// Where a plot's axes are and what they show, recorded by drawAxes (PlotKit.h) so a viewer
// can read values under a pointer (`rotorsim live`'s hover read-outs). Labels carry their
// unit in brackets, as the axes print them: "Rotor speed f [Hz]".
struct PlotArea {
  PixelRect area;
  double xMin = 0, xMax = 1, yMin = 0, yMax = 1;  // linear, y up
  std::string xLabel, yLabel;
  int field = -1;          // index into Scene::fields of the colour-mapped field over the area, -1 = none
  std::string valueLabel;  // what that field's values are, with the unit: "Pressure p [MPa]"
};

// A waterfall's oblique projection, recorded by drawWaterfall (ThreeDFigures.h) for read-outs:
// the value a of slice s at frequency f is drawn at
//   x = x0 + (f - fMin) / (fMax - fMin) * frontWidth + (s - sMin) / (sMax - sMin) * depthDx,
//   y = yFloor - (a - aMin) / (aMax - aMin) * frontHeight - (s - sMin) / (sMax - sMin) * depthDy.
struct WaterfallArea {
  PixelRect area;  // the floor and everything above it
  float x0 = 0, frontWidth = 1, depthDx = 0, yFloor = 0, frontHeight = 1, depthDy = 0;
  double fMin = 0, fMax = 1, sMin = 0, sMax = 1, aMin = 0, aMax = 1;  // a: as drawn (log10 if logAmplitude)
  std::vector<double> speeds;     // the drawn slices' rotor speeds, ascending (front to back)
  std::vector<double> frequency;  // bins
  std::vector<double> amplitude;  // [slice * bins + bin], as drawn, clamped to the axis
  bool logAmplitude = false;
  std::string amplitudeLabel;     // with the unit, "Amplitude S2.x [µm]"
};

struct TextItem {
  float x = 0, y = 0;          // anchor point [px]
  std::string text;            // UTF-8
  float sizePt = 9;            // at the scene's dpi
  float alignX = 0, alignY = 0;  // 0 left/top, 0.5 centre, 1 right/bottom of the text box
  bool vertical = false;       // rotated 90° counter-clockwise (reads bottom to top)
  bool bold = false;           // titles only
  Rgba8 color{0, 0, 0, 255};
  friend bool operator==(const TextItem&, const TextItem&) = default;
};

// A part of the picture that changes seldom while the rest moves (the dashboard's waterfall
// gets a slice every few frames; its lines are most of the frame's triangles): its canvas and
// text are drawn on the scene's background, clipped to `rect`, before every other layer. A
// Renderer keeps the pixels it drew and, while a region's content is the same as then, copies
// them instead of drawing it again (render/RegionCache.h). Later layers that reach into `rect`
// are drawn over it, so a region should own its rectangle (render/SceneRegion.h builds one).
struct SceneRegion {
  PixelRect rect;  // [px], whole pixels
  Canvas canvas;
  std::vector<TextItem> texts;
};

struct Scene {
  int width = 0, height = 0;  // [px]
  double dpi = 300;           // sets the pixel size of points (text, line widths)
  // Samples per pixel: 4 for print figures; 1 for video frames, whose canvases feather
  // their edges instead (Canvas::feather), because llvmpipe's resolve alone takes ~20 ms
  // at 1920 x 1080.
  int samples = 4;
  Rgba8 background{255, 255, 255, 255};
  std::vector<SceneRegion> regions;
  Canvas underlay;
  std::vector<SurfaceLayer> surfaces;
  std::vector<FieldLayer> fields;
  Canvas canvas;
  std::vector<TextItem> texts;
  std::vector<PlotArea> plotAreas;  // read-outs only; not drawn
  std::vector<WaterfallArea> waterfalls;  // read-outs only; not drawn

  float px(float points) const { return float(points * dpi / 72.0); }
};

}  // namespace rotorsim
