// Figures from a recorded run: a run file written with core/io's RunFileWriter, read back
// and turned into figure data. Signals are closed forms, so the expected numbers are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/InputError.h"
#include "core/io/RunFile.h"
#include "render/FieldFigure.h"
#include "render/PlotFigures.h"
#include "render/RunFigureData.h"

namespace rotorsim {
namespace {

// 2 s at a constant 200 Hz sampled at 8 kHz: shaft_x = A sin(2 pi 200 t) with A = 10 µm (pure
// 1X), the ring at 0.4 of the rotor speed, one field snapshot of the Ocvirk film. At constant
// speed the waterfall's window is T = 1/(0.1 x 200 Hz) = 50 ms (core/post/Waterfall.h), so
// 200 Hz falls on bin 10 exactly: no scalloping, no chirp smear, the peak reads A.
std::string writeRun() {
  const std::string path = ::testing::TempDir() + "render_run.h5";
  RunLayout layout;
  layout.dofNames = {"shaft_x", "shaft_y"};
  layout.ringNames = {"ring A"};
  layout.filmNames = {"inner A"};
  const FilmExample film = ocvirkFilm(32, 8);
  layout.filmCellsCircumferential = {32};
  layout.filmCellsAxial = {8};
  layout.sampleRate = 8000;
  layout.fieldInterval = 1.0;
  RunMeta meta;
  meta.programVersion = ROTORSIM_VERSION;
  meta.model = "two-phase";
  RunFileWriter w(path, layout, meta);
  RunSample s = RunSample::sizedFor(layout);
  double phase = 0;
  const int n = 16000;
  for (int k = 0; k < n; ++k) {
    const double t = k / 8000.0, f = 200.0;
    s.time = t;
    s.rotorSpeed = f;
    s.dof = {10e-6 * std::sin(phase), 10e-6 * std::cos(phase)};
    s.ringSpeed = {0.4 * f};
    w.appendSample(s);
    phase += 2 * M_PI * f / 8000.0;
  }
  w.appendFields(0, 1.0, film.result.pressure, film.result.fraction);
  w.finish("complete", (n - 1) / 8000.0);
  return path;
}

TEST(RunFigureData, RingSpeedRatioOfTheRecordedRings) {
  const std::string path = writeRun();
  const RunData run = readRunFile(path);
  const LinePlotData d = ringSpeedFromRun(run, path);
  ASSERT_EQ(d.series.size(), 1u);
  EXPECT_EQ(d.series[0].name, "ring A");
  EXPECT_EQ(d.series[0].model, "two-phase");
  ASSERT_EQ(d.series[0].y.size(), 16000u);
  for (double r : d.series[0].y) ASSERT_NEAR(r, 0.4, 1e-12);
}

TEST(RunFigureData, SpectrumOfAPureSynchronousSignal) {
  const std::string path = writeRun();
  const RunData run = readRunFile(path);
  const SpectrumMap m = spectrumFromRun(run, path, "shaft_x");
  ASSERT_FALSE(m.speed.empty());
  const std::size_t bins = m.frequency.size();
  const double df = m.frequency[1] - m.frequency[0];
  for (std::size_t s = 0; s < m.speed.size(); ++s) {
    const auto first = m.amplitude.begin() + s * bins;
    const auto peak = std::max_element(first, first + bins);
    EXPECT_NEAR(m.speed[s], 200.0, 1e-9);
    EXPECT_NEAR(m.frequency[peak - first], 200.0, 0.01 * df) << "slice " << s;
    EXPECT_NEAR(*peak, 10.0, 0.01) << "slice " << s;  // [µm]
  }
  EXPECT_THROW(spectrumFromRun(run, path, "no_such_dof"), InputError);
}

TEST(RunFigureData, FieldSnapshotDrawsAsAFilm) {
  const std::string path = writeRun();
  const RunData run = readRunFile(path);
  EXPECT_EQ(filmIndexInRun(run, path, "inner A"), 0);
  EXPECT_THROW(filmIndexInRun(run, path, "outer B"), InputError);
  const FieldSnapshot snap = readFieldSnapshot(path, 0, 0);
  const FilmExample ex = filmFromSnapshot(run, path, 0, snap, 0.01);
  const FilmExample original = ocvirkFilm(32, 8);
  EXPECT_EQ(ex.result.pressure, original.result.pressure);
  EXPECT_TRUE(ex.result.gap.empty());  // not recorded: drawn without the min-gap line
  // Draws (the layout accepts a result without gaps or supply cells).
  Renderer r;
  FieldFigureOptions o;
  o.size.widthPx = 300;
  o.size.heightPx = 200;
  o.size.dpi = 72;
  const Figure f = renderFieldFigure(r, ex.spec, ex.result, o);
  EXPECT_EQ(f.image.width, 300);
}

}  // namespace
}  // namespace rotorsim
