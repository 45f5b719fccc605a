// The run-up analysis from a run file: a synthetic run-up written with RunFileWriter, read
// back and analysed; the known content must come out in analysis.json's keys.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/InputError.h"
#include "core/io/RunFile.h"
#include "core/post/RunUpAnalysis.h"

namespace rotorsim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RunUpAnalysis, SyntheticRunFileGivesKnownSummary) {
  RunLayout layout;
  layout.dofNames = {"S2.x", "S2.y", "B1.shaft.x", "B1.shaft.y", "B1.ring.x", "B1.ring.y"};
  layout.ringNames = {"B1.ring"};
  layout.filmNames = {"B1.inner", "B1.outer"};
  layout.filmCellsCircumferential = {4, 4};
  layout.filmCellsAxial = {2, 2};
  layout.sampleRate = 10000.0;
  layout.fieldInterval = 0.5;
  const auto path = std::filesystem::temp_directory_path() /
                    ("rotorsim_analysis_" + std::to_string(::getpid()) + ".h5");
  const double fs = 10000.0, f0 = 333.0, rate = 2667.0 / 5.0;  // paper Sect. 3 ramp
  {
    RunFileWriter w(path.string(), layout, RunMeta{.programVersion = "test", .model = "two-phase"}, 1024);
    RunSample s = RunSample::sizedFor(layout);
    const std::vector<double> cells(8, 1e5);
    for (int k = 0; k < 50000; ++k) {
      const double t = k / fs, f = f0 + rate * t;
      const double phase = 2 * kPi * (f0 * t + 0.5 * rate * t * t);
      s.time = t;
      s.rotorSpeed = f;
      // Disk: 1 um forward 1X plus a 2 um, 0.4X forward whirl between 1400 and 2400 Hz.
      double x = 1e-6 * std::cos(phase), y = 1e-6 * std::sin(phase);
      if (f >= 1400 && f <= 2400) x += 2e-6 * std::cos(0.4 * phase), y += 2e-6 * std::sin(0.4 * phase);
      s.dof = {x, y, 5e-6 * std::cos(phase) + 3e-6, 5e-6 * std::sin(phase) + 4e-6, 3e-6, 4e-6};
      // Max |e_S - e_R| = 5 um -> eps_S = 5/8.5; |e_R| = 5 um -> eps_FRB = 5/30.
      s.ringSpeed = {0.3 * f};
      s.minFraction = {1.0 - 0.15 * std::exp(-std::pow((f - 2415.0) / 30.0, 2)),
                       1.0 - 0.08 * std::exp(-std::pow((f - 2415.0) / 30.0, 2))};
      // Patch means: a shallower dip, deepest at 2000 Hz.
      s.minPatchFraction = {1.0 - 0.05 * std::exp(-std::pow((f - 2000.0) / 30.0, 2)), 1.0};
      s.minGap = {1e-6, 2e-6};
      s.contact = {static_cast<std::uint8_t>((k >= 1000 && k < 1100) || (k >= 3000 && k < 3050)), 0};
      w.appendSample(s);
      if (k % 5000 == 0) {
        w.appendFields(0, t, cells, cells);
        w.appendFields(1, t, cells, cells);
      }
    }
    w.finish("complete", 49999 / fs);
  }
  const RunData run = readRunFile(path.string());
  std::filesystem::remove(path);
  const RunUpAnalysis a = analyzeRunUp(run, {{"S2", "S2.x", "S2.y", 0}},
                                       {{"B1", "B1.shaft.x", "B1.shaft.y", "B1.ring.x", "B1.ring.y", 0}});
  const nlohmann::json j = analysisJson(a);
  const double window = a.sensors[0].waterfall.window.speedChangePerWindow;
  const double bin = a.sensors[0].waterfall.window.binWidth;
  const auto& s2 = j["sensors"]["S2"];
  ASSERT_EQ(s2["whip_ranges_Hz"].size(), 1u);
  EXPECT_NEAR(s2["whip_ranges_Hz"][0][0].get<double>(), 1400.0, window);
  EXPECT_NEAR(s2["whip_ranges_Hz"][0][1].get<double>(), 2400.0, window);
  EXPECT_NEAR(s2["whip_frequencies_Hz"][0].get<double>(), 0.4 * 1900.0, bin);
  EXPECT_NEAR(s2["whip_branches"][0]["whirl_ratio_to_shaft"].get<double>(), 0.4, 0.01);
  // Ring at 0.3 Omega: 0.4 / ((1 + 0.3)/2) = 0.615.
  EXPECT_NEAR(s2["whip_branches"][0]["whirl_ratio_to_mean_speed"].get<double>(), 0.4 / 0.65, 0.01);
  EXPECT_EQ(s2["window"]["rule"], "speed");
  EXPECT_NEAR(j["bearings"]["B1"]["eps_S_max"].get<double>(), 5.0 / 8.5, 1e-9);
  EXPECT_NEAR(j["bearings"]["B1"]["eps_FRB_max"].get<double>(), 5.0 / 30.0, 1e-9);
  // F_min: 0.85 and 0.92 at 2415 Hz (the numbers of the paper's Fig. 13, planted here);
  // the sample nearest 2415 Hz is 1/fs * rate = 0.053 Hz away at most.
  const auto& fi = j["films"]["B1.inner"];
  EXPECT_NEAR(fi["lubricant_fraction_min"].get<double>(), 0.85, 1e-5);
  EXPECT_NEAR(fi["at_speed_Hz"].get<double>(), 2415.0, 0.06);
  EXPECT_NEAR(j["films"]["B1.outer"]["lubricant_fraction_min"].get<double>(), 0.92, 1e-5);
  EXPECT_NEAR(fi["lubricant_fraction_min_patch"].get<double>(), 0.95, 1e-5);
  EXPECT_NEAR(fi["patch_at_speed_Hz"].get<double>(), 2000.0, 0.06);
  EXPECT_EQ(fi["contact_events"].get<int>(), 2);
  EXPECT_EQ(fi["contact_samples"].get<int>(), 150);
  // 2415 Hz is reached at t = (2415 - 333)/533.4 = 3.903 s; snapshots every 0.5 s -> #8 (4.0 s).
  EXPECT_EQ(fi["nearest_snapshot"].get<int>(), 8);
  // Ring speed ratio over speed is the planted 0.3 in every bin.
  for (double r : a.bearings[0].ringSpeedRatio.mean) EXPECT_NEAR(r, 0.3, 1e-12);
  EXPECT_THROW(analyzeRunUp(run, {{"S9", "S9.x", "S9.y", 0}}, {}), InputError);
}

}  // namespace
}  // namespace rotorsim
