// Table 5 from two synthetic run-ups whose branches are the paper's Half-Sommerfeld and
// two-phase ranges (tests/support/SyntheticRunFile.h): the rows must give them back within
// one window's speed change, the resonance within one window of the Jeffcott peak.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "core/InputError.h"
#include "core/post/RunUpChannels.h"
#include "core/post/Table5.h"
#include "core/post/Waterfall.h"
#include "tests/support/SyntheticRunFile.h"

namespace rotorsim {
namespace {

RunUpAnalysis analyseSynthetic(const testing::SyntheticRunSpec& spec) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("rotorsim_table5_" + std::to_string(::getpid()) + "_" + spec.model + ".h5");
  testing::writeSyntheticRun(path.string(), spec);
  const RunData run = readRunFile(path.string());
  std::filesystem::remove(path);
  return analyzeRunUp(run, sensorsFromLayout(run.layout), bearingsFromLayout(run.layout, path.string()));
}

struct Table5Test : ::testing::Test {
  static void SetUpTestSuite() {
    testing::SyntheticRunSpec hs, tp;
    tp.model = "two-phase";
    tp.whip1From = 670, tp.whip1To = 1070, tp.whip2From = 1303, tp.whip2To = 2511;
    hs.fieldInterval = tp.fieldInterval = 1.0;
    halfSommerfeld = new RunUpAnalysis(analyseSynthetic(hs));
    twoPhase = new RunUpAnalysis(analyseSynthetic(tp));
  }
  static void TearDownTestSuite() {
    delete halfSommerfeld;
    delete twoPhase;
  }
  static RunUpAnalysis* halfSommerfeld;
  static RunUpAnalysis* twoPhase;
};
RunUpAnalysis* Table5Test::halfSommerfeld = nullptr;
RunUpAnalysis* Table5Test::twoPhase = nullptr;

TEST_F(Table5Test, OurColumnsGiveThePlantedBranchesBack) {
  const Table5 t = buildTable5(*halfSommerfeld, "hs.h5", *twoPhase, "tp.h5");
  ASSERT_EQ(t.columns.size(), 5u);
  const double window = halfSommerfeld->sensors[1].waterfall.window.speedChangePerWindow;
  ASSERT_GT(window, 10.0);  // 16.7 Hz for the paper's 5 s ramp (core/post/Waterfall.h)
  ASSERT_LT(window, 20.0);
  const Table5Column& hs = t.columns[3];
  const Table5Column& tp = t.columns[4];
  EXPECT_NEAR(hs.whip1.from, 658, window);
  EXPECT_NEAR(hs.whip1.to, 1038, window);
  EXPECT_NEAR(hs.whip2.from, 1329, window);
  EXPECT_NEAR(hs.whip2.to, 2368, window);
  EXPECT_NEAR(tp.whip1.from, 670, window);
  EXPECT_NEAR(tp.whip1.to, 1070, window);
  EXPECT_NEAR(tp.whip2.from, 1303, window);
  EXPECT_NEAR(tp.whip2.to, 2511, window);
  // Jeffcott peak f_n / sqrt(1 - 2 zeta^2) = 1122.8 Hz (f_n = 1120 Hz, zeta = 0.05).
  EXPECT_NEAR(hs.resonance, 1120 / std::sqrt(1 - 2 * 0.05 * 0.05), window);
  EXPECT_FALSE(hs.resonanceAtEdge);
  // Third branch at the bearing plane from 2500 Hz to the end (3000 Hz).
  EXPECT_NEAR(hs.whip3.from, 2500, window);
  EXPECT_NEAR(hs.whip3.to, 3000, window);
  EXPECT_EQ(hs.diskBranches.size(), 2u);  // the third is not at the disk
  EXPECT_EQ(hs.bearingBranches.size(), 3u);
  // F_min 0.85 inner, 0.92 outer at 2415 Hz (planted; paper Fig. 13's numbers).
  EXPECT_NEAR(tp.fMinInner, 0.85, 1e-6);
  EXPECT_NEAR(tp.fMinOuter, 0.92, 1e-6);
  EXPECT_NEAR(tp.fMinInnerSpeed, 2415, 0.06);  // nearest sample: 2667 Hz/s / 10 kHz apart
}

TEST_F(Table5Test, PaperColumnsAreTable5OfSection3) {
  // docs/model.md#what-the-study-reports / seed paper Sect. 3, Table 5 and the text to Fig. 13.
  const auto p = paperTable5Columns();
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].whip1.from, 333);
  EXPECT_EQ(p[0].whip2.to, 2633);
  EXPECT_EQ(p[0].resonance, 1133);
  EXPECT_EQ(p[1].whip2.from, 1329);
  EXPECT_EQ(p[1].resonance, 1126);
  EXPECT_EQ(p[2].whip2.to, 2511);
  EXPECT_EQ(p[2].resonance, 1115);
  EXPECT_EQ(p[2].fMinInner, 0.85);
  EXPECT_EQ(p[2].fMinOuter, 0.92);
  EXPECT_FALSE(p[0].whip3.found());  // not measured at the bearing plane
}

TEST_F(Table5Test, MarkdownAndJsonCarryTheRows) {
  const Table5 t = buildTable5(*halfSommerfeld, "hs.h5", *twoPhase, "tp.h5");
  const std::string md = table5Markdown(t);
  EXPECT_NE(md.find("| 1st oil whip [Hz] | 333–1033 | 658–1038 | 670–1070 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Synchr. resonance [Hz] | 1133 | 1126 | 1115 |"), std::string::npos) << md;
  EXPECT_NE(md.find("0.850 / 0.920"), std::string::npos) << md;
  // The patch means' row (planted half as deep: 0.925 / 0.960), "–" for the paper's columns.
  // The half-Sommerfeld column has no fraction: "–" there too.
  EXPECT_NE(md.find("| F_min over 22.5° x L/4 patches [-] | – | – | – | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("0.925 / 0.960"), std::string::npos) << md;
  const nlohmann::json j = table5Json(t);
  ASSERT_EQ(j["columns"].size(), 5u);
  EXPECT_EQ(j["columns"][0]["oil_whip_1_Hz"]["to_Hz"].get<double>(), 1033);
  EXPECT_TRUE(j["columns"][0]["lubricant_fraction_min_inner"].is_null());
  EXPECT_NEAR(j["columns"][4]["oil_whip_2_Hz"]["to_Hz"].get<double>(), 2511, 20);
  EXPECT_THROW(buildTable5(*halfSommerfeld, "", *twoPhase, "", "S9"), InputError);
}

// The row rule takes the journal's whip. A run-up with the journal whipping at a locked
// 300 Hz in its ring (637-1100 Hz rotor speed, 3 um) and the ring whirling in the housing at
// 0.16X (700-1300 Hz, 4 um, larger): at the disk both are seen; the bearing's
// journal-in-ring spectrum carries the whip, its ring-in-housing spectrum the ring whirl.
// The branches must be labelled so, and the 1st oil whip row must be the whip's range
// (not 700-1300 Hz, the widest branch starting below the resonance).
TEST(Table5Rule, FirstOilWhipIsTheJournalsBranch) {
  constexpr double pi = std::numbers::pi;
  const double fs = 10000.0, f0 = 333.0, rate = (3000.0 - 333.0) / 5.0;
  const std::size_t n = 50000;
  std::vector<double> speed(n), disk(n), journalInRing(n), ringInHousing(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = k / fs, f = f0 + rate * t, phase = 2 * pi * (f0 * t + 0.5 * rate * t * t);
    speed[k] = f;
    const double x1 = 1e-6 * testing::jeffcottAmplitude(f) * std::cos(phase);
    const double whip = f >= 637 && f <= 1100 ? 3e-6 * std::cos(2 * pi * 300.0 * t) : 0.0;
    const double ring = f >= 700 && f <= 1300 ? 4e-6 * std::cos(0.16 * phase) : 0.0;
    disk[k] = x1 + whip + ring;
    journalInRing[k] = 0.3 * x1 + whip;
    ringInHousing[k] = 0.2 * x1 + ring;
  }
  RunUpAnalysis a;
  SensorAnalysis s;
  s.name = "S2";
  s.waterfall = computeWaterfall(disk, speed, fs);
  s.whip = detectOilWhip(s.waterfall);
  a.sensors.push_back(s);
  BearingAnalysis b;
  b.name = "B1";
  b.journalInRing = computeWaterfall(journalInRing, speed, fs);
  b.ringInHousing = computeWaterfall(ringInHousing, speed, fs);
  a.bearings.push_back(b);
  locateBranches(a);
  const auto& ranges = a.sensors[0].whip.ranges;
  ASSERT_EQ(ranges.size(), 2u);
  const double window = s.waterfall.window.speedChangePerWindow;
  EXPECT_EQ(ranges[0].strongestIn, "journal in ring");
  EXPECT_EQ(ranges[1].strongestIn, "ring in housing");
  // Along each branch its own film's spectrum reads its amplitude (Grandke-interpolated),
  // the other film's only leakage: the other component's burst edges (a tone switched on
  // within the window spreads over many bins), under a seventh of it.
  EXPECT_NEAR(ranges[0].journalInRingAmplitude, 3.0, 0.15);
  EXPECT_LT(ranges[0].ringInHousingAmplitude, 3.0 / 7);
  EXPECT_NEAR(ranges[1].ringInHousingAmplitude, 4.0, 0.2);
  EXPECT_LT(ranges[1].journalInRingAmplitude, 4.0 / 7);
  const Table5Column c = table5Column(a, "test", "synthetic", "S2", "S2");
  EXPECT_NEAR(c.resonance, 1120 / std::sqrt(1 - 2 * 0.05 * 0.05), window);
  EXPECT_NEAR(c.whip1.from, 637, window);
  EXPECT_NEAR(c.whip1.to, 1100, window);
  EXPECT_EQ(c.whip1.strongestIn, "journal in ring");
  EXPECT_FALSE(c.whip2.found());  // the ring whirl starts below the resonance and is no row
  ASSERT_EQ(c.diskBranches.size(), 2u);
  const std::string md = table5Markdown({"S2", "S2", {c}, ""});
  EXPECT_NE(md.find("(300 Hz, "), std::string::npos) << md;
  EXPECT_NE(md.find("ring in housing"), std::string::npos) << md;
}

}  // namespace
// The 3rd whip is a later branch at the bearing plane, not the plane's own view of the 2nd
// whip that starts a few Hz after the disk's (the paper rotor at 8.5 um and 3 bar, two-phase:
// S2 1186-2788 Hz, B1 1190-2788 Hz; with a later B1 branch from 2480 Hz, that one).
TEST(Table5, ThirdWhipIsNotTheSecondSeenAtTheBearingPlane) {
  const char* j = "journal in ring";
  const std::vector<SpeedRange> disk = {{641, 1074, false, 530, 0.63, j}, {1186, 2788, false, 980, 0.52, j}};
  std::vector<SpeedRange> plane = {{645, 1070, false, 530, 0.63, j}, {1190, 2788, false, 975, 0.52, j}};
  const OilWhips a = oilWhips(disk, 1080, plane);
  EXPECT_EQ(a.first.from, 641);
  EXPECT_EQ(a.second.from, 1186);
  EXPECT_FALSE(a.third.found());
  plane.push_back({2480, 2992, false, 1600, 0.6, j});
  const OilWhips b = oilWhips(disk, 1080, plane);
  ASSERT_TRUE(b.third.found());
  EXPECT_EQ(b.third.from, 2480);
  // A plane whose 2nd whip is shorter than its 3rd (half-Sommerfeld at 6.5 um and 1 bar: B1
  // 1373-1877 and 2243-2788 Hz against S2's 2nd from 1365 Hz): the 3rd is still the later one.
  const OilWhips c = oilWhips({{1365, 2255, false, 1029, 0.58, j}}, 1105,
                              {{1373, 1877, false, 989, 0.61, j}, {2243, 2788, false, 1516, 0.6, j}});
  ASSERT_TRUE(c.third.found());
  EXPECT_EQ(c.third.from, 2243);
}

}  // namespace rotorsim
