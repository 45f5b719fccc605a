// Golden images of every figure type, rendered from the closed-form data of
// render/SyntheticData.h at 600 x 400 px and 100 dpi (text at its print size in points).
#include <gtest/gtest.h>

#include "render/DashboardFigure.h"
#include "render/FieldFigure.h"
#include "render/PlotFigures.h"
#include "render/ThreeDFigures.h"
#include "render/SyntheticData.h"
#include "tests/render/GoldenImage.h"

namespace rotorsim {
namespace {

FigureSize goldenSize() {
  FigureSize s;
  s.widthPx = 600;
  s.heightPx = 400;
  s.dpi = 100;
  return s;
}

Renderer& sharedRenderer() {
  static Renderer renderer;  // one context for the whole test program (test-local)
  return renderer;
}

TEST(GoldenFigure, Field) {
  const FilmExample film = ocvirkFilm();
  FieldFigureOptions o;
  o.size = goldenSize();
  const Figure fig = renderFieldFigure(sharedRenderer(), film.spec, film.result, o);
  testing::expectMatchesGolden("field", fig.image, fig.metadata);
}

// Gauge pressure p - p_amb on the diverging map, centred on ambient.
TEST(GoldenFigure, FieldGauge) {
  const FilmExample film = ocvirkFilm(64, 16, 0.7, 120.0);
  FieldFigureOptions o;
  o.size = goldenSize();
  o.gaugePressure = true;
  const Figure fig = renderFieldFigure(sharedRenderer(), film.spec, film.result, o);
  testing::expectMatchesGolden("field-gauge", fig.image, fig.metadata);
}

TEST(GoldenFigure, Surface) {
  const FilmExample film = ocvirkFilm();
  const Figure fig = renderSurfaceFigure(sharedRenderer(), film.spec, film.result, goldenSize());
  testing::expectMatchesGolden("surface", fig.image, fig.metadata);
}

TEST(GoldenFigure, Orbit) {
  const Figure fig = renderOrbitFigure(sharedRenderer(), whirlOrbits(), goldenSize());
  testing::expectMatchesGolden("orbit", fig.image, fig.metadata);
}

TEST(GoldenFigure, Spectrogram) {
  const Figure fig = renderSpectrogramFigure(sharedRenderer(), runUpSpectrum(), goldenSize());
  testing::expectMatchesGolden("spectrogram", fig.image, fig.metadata);
}

TEST(GoldenFigure, Waterfall) {
  const Figure fig = renderWaterfallFigure(sharedRenderer(), runUpSpectrum(40, 200), goldenSize());
  testing::expectMatchesGolden("waterfall", fig.image, fig.metadata);
}

TEST(GoldenFigure, Eccentricity) {
  const Figure fig = renderLinePlotFigure(sharedRenderer(), eccentricityCurves(), goldenSize(), "eccentricity");
  testing::expectMatchesGolden("eccentricity", fig.image, fig.metadata);
}

TEST(GoldenFigure, RingSpeed) {
  const Figure fig = renderLinePlotFigure(sharedRenderer(), ringSpeedCurves(), goldenSize(), "ring-speed");
  testing::expectMatchesGolden("ring-speed", fig.image, fig.metadata);
}

// The dashboard at half the video size (960 x 540, 72 dpi: the same layout in points).
TEST(GoldenFigure, Dashboard) {
  DashboardOptions o;
  o.width = 960;
  o.height = 540;
  o.dpi = 72;
  const Figure fig = renderDashboardFigure(sharedRenderer(), dashboardExample(0.7), o);
  testing::expectMatchesGolden("dashboard", fig.image, fig.metadata);
}

}  // namespace
}  // namespace rotorsim
