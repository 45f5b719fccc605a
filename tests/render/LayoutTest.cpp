// Layout of every figure at the print sizes of docs/architecture.md#figures and the golden size: no text
// reaches outside the image (a cut-off label) and no two texts overlap.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "render/DashboardFigure.h"
#include "render/FieldFigure.h"
#include "render/PlotFigures.h"
#include "render/SyntheticData.h"
#include "render/ThreeDFigures.h"

namespace rotorsim {
namespace {

struct Box {
  float x0, y0, x1, y1;
};

// The box a TextItem covers, as Renderer::drawText places it (rotated about its anchor).
Box textBox(const FontSet& fonts, const TextItem& t) {
  const TextSize s = fonts.measure(t.text, t.sizePt, t.bold);
  const float left = t.x - t.alignX * s.width, top = t.y - t.alignY * s.height;
  if (!t.vertical) return {left, top, left + s.width, top + s.height};
  // (dx, dy) -> (dy, -dx) about the anchor.
  return {t.x + (top - t.y), t.y - (left + s.width - t.x), t.x + (top + s.height - t.y), t.y - (left - t.x)};
}

void expectTextsInsideAndApart(const FontSet& fonts, const Scene& s, const std::string& what) {
  // The scene's texts and its regions' (the dashboard's waterfall), all in one picture.
  std::vector<TextItem> texts = s.texts;
  for (const SceneRegion& r : s.regions) texts.insert(texts.end(), r.texts.begin(), r.texts.end());
  std::vector<Box> boxes;
  for (const TextItem& t : texts) {
    const Box b = textBox(fonts, t);
    EXPECT_GE(b.x0, -1) << what << ": \"" << t.text << "\" cut off on the left";
    EXPECT_GE(b.y0, -1) << what << ": \"" << t.text << "\" cut off at the top";
    EXPECT_LE(b.x1, s.width + 1) << what << ": \"" << t.text << "\" cut off on the right";
    EXPECT_LE(b.y1, s.height + 1) << what << ": \"" << t.text << "\" cut off at the bottom";
    boxes.push_back(b);
  }
  // Line boxes include the font's ascent and descent, so neighbours may touch by a few px.
  const float slack = fonts.pixels(1.5f);
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const Box& a = boxes[i];
      const Box& b = boxes[j];
      const float ox = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), oy = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
      EXPECT_FALSE(ox > slack && oy > slack) << what << ": \"" << texts[i].text << "\" overlaps \"" << texts[j].text
                                             << "\"";
    }
}

struct Size {
  int w, h;
  double dpi;
};

class FigureLayout : public ::testing::TestWithParam<Size> {};

TEST_P(FigureLayout, TextsInsideTheImageAndApart) {
  const Size z = GetParam();
  const FontSet fonts(z.dpi);
  const std::string at = " at " + std::to_string(z.w) + "x" + std::to_string(z.h) + "@" + std::to_string(int(z.dpi));
  auto blank = [&] {
    Scene s;
    s.width = z.w;
    s.height = z.h;
    s.dpi = z.dpi;
    return s;
  };
  const PixelRect all{0, 0, float(z.w), float(z.h)};
  const FilmExample film = ocvirkFilm();
  {
    FieldFigureOptions o;
    o.size.widthPx = z.w;
    o.size.heightPx = z.h;
    o.size.dpi = z.dpi;
    expectTextsInsideAndApart(fonts, buildFieldScene(fonts, film.spec, film.result, o), "field" + at);
  }
  {
    Scene s = blank();
    drawPressureSurface(s, fonts, all, film.spec, film.result, "surface");
    expectTextsInsideAndApart(fonts, s, "surface" + at);
  }
  {
    Scene s = blank();
    drawOrbitPlot(s, fonts, all, whirlOrbits());
    expectTextsInsideAndApart(fonts, s, "orbit" + at);
  }
  {
    Scene s = blank();
    drawSpectrogram(s, fonts, all, runUpSpectrum(), "Spectrogram");
    expectTextsInsideAndApart(fonts, s, "spectrogram" + at);
  }
  {
    Scene s = blank();
    drawWaterfall(s, fonts, all, runUpSpectrum(), "Waterfall");
    expectTextsInsideAndApart(fonts, s, "waterfall" + at);
  }
  for (const LinePlotData& d : {eccentricityCurves(), ringSpeedCurves()}) {
    Scene s = blank();
    drawLinePlot(s, fonts, all, d);
    expectTextsInsideAndApart(fonts, s, d.title + at);
  }
}

TEST(LinePlotLegend, MovesToAFreeCornerRatherThanHideACurve) {
  // A curve that runs along the top right (the two-phase third whip's eccentricity at 0.86,
  // 2700-3000 Hz, sat under the legend of the study's Fig. 12): the legend goes to the free top
  // left. A curve that leaves the top right free keeps it there (the golden figures), and so
  // does an animation frame (fixed axes), whose legend must not jump as the curves grow.
  const FontSet fonts(100);
  auto legendTextX = [&](const std::vector<double>& y, bool animation = false) {
    LinePlotData d;
    d.title = "t";
    d.xLabel = "x [-]";
    d.yLabel = "y [-]";
    d.yMin = 0, d.yMax = 1;
    if (animation) d.xMin = 0, d.xMax = 1;
    Series c;
    c.name = "the curve";
    for (int i = 0; i <= 100; ++i) {
      c.x.push_back(i / 100.0);
      c.y.push_back(y[i]);
    }
    d.series.push_back(c);
    Scene s;
    s.width = 600;
    s.height = 400;
    s.dpi = 100;
    drawLinePlot(s, fonts, {0, 0, 600, 400}, d);
    for (const TextItem& t : s.texts)
      if (t.text == "the curve") return t.x;
    return -1.0f;
  };
  std::vector<double> highRight(101), low(101);
  for (int i = 0; i <= 100; ++i) {
    highRight[i] = i >= 60 ? 0.95 : 0.1;
    low[i] = 0.1;
  }
  EXPECT_LT(legendTextX(highRight), 300.0f);
  EXPECT_GT(legendTextX(low), 300.0f);
  EXPECT_GT(legendTextX(highRight, true), 300.0f);
}

// Golden size; double column (175 x 110 mm) and single column (85 x 110 mm) at 300 dpi.
// (The two stacked field panels need about 100 mm of height at 85 mm width: at 85 x 70 mm
// the colour-bar label "Lubricant fraction F [−]" is longer than its bar even at 7 pt.)
INSTANTIATE_TEST_SUITE_P(PrintSizes, FigureLayout,
                         ::testing::Values(Size{600, 400, 100}, Size{2067, 1299, 300}, Size{1004, 1299, 300}));

TEST(DashboardLayout, TextsInsideTheFrameAndApart) {
  const FontSet fonts(144);
  expectTextsInsideAndApart(fonts, buildDashboardScene(fonts, dashboardExample(0.7), {}), "dashboard");
}

}  // namespace
}  // namespace rotorsim
