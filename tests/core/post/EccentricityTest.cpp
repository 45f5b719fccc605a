// Normalised eccentricities (paper Eq. 17), binning over speed, run-up minimum.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/post/Eccentricity.h"
#include "core/post/SpeedBins.h"

namespace rotorsim {
namespace {

TEST(Eccentricity, Equation17WithPythagoreanTriples) {
  // Journal at (9, 12) um, ring at (6, 8) um: |e_S - e_R| = |(3, 4)| = 5 um, |e_R| = 10 um.
  // eps_S = 5/8.5, eps_FRB = 10/30 with the Table 3 clearances.
  const std::vector<double> sx{9e-6, 0.0}, sy{12e-6, 0.0}, rx{6e-6, 0.0}, ry{8e-6, 0.0};
  const std::vector<double> ci{8.5e-6}, ca{30e-6};
  const auto e = normalisedEccentricity(sx, sy, rx, ry, ci, ca);
  EXPECT_NEAR(e.shaft[0], 5.0 / 8.5, 1e-15);
  EXPECT_NEAR(e.ring[0], 10.0 / 30.0, 1e-15);
  EXPECT_EQ(e.shaft[1], 0.0);
  // Per-sample clearances (thermal expansion): c_i = 7.5 um at sample 0 -> 5/7.5.
  const std::vector<double> ci2{7.5e-6, 8.0e-6}, ca2{25e-6, 26e-6};
  const auto e2 = normalisedEccentricity(sx, sy, rx, ry, ci2, ca2);
  EXPECT_NEAR(e2.shaft[0], 5.0 / 7.5, 1e-15);
  EXPECT_NEAR(e2.ring[0], 10.0 / 25.0, 1e-15);
  EXPECT_THROW(normalisedEccentricity(sx, sy, rx, ry, std::vector<double>{1, 2, 3}, ca), std::invalid_argument);
}

TEST(SpeedBins, MaxMeanMinPerBin) {
  // value = speed on 0.0, 0.1, ..., 99.9 Hz in 10 Hz bins: each bin holds 100 samples,
  // max = upper sample (9.9 + 10 k), min = 10 k, mean = 10 k + 4.95.
  std::vector<double> f(1000);
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = 0.1 * static_cast<double>(k) + 1e-9;
  const SpeedBins b = binOverSpeed(f, f, 10.0);
  ASSERT_EQ(b.from.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(b.count[k], 100u);
    EXPECT_NEAR(b.max[k], 10.0 * k + 9.9, 1e-6);
    EXPECT_NEAR(b.min[k], 10.0 * k, 1e-6);
    EXPECT_NEAR(b.mean[k], 10.0 * k + 4.95, 1e-6);
    EXPECT_DOUBLE_EQ(b.from[k], 10.0 * k);
    EXPECT_NEAR(b.speed[k], 10.0 * k + 4.95, 1e-6);  // mean speed of the bin's samples (value = speed)
  }
}

TEST(SpeedBins, RunUpMinimumWithTimeAndSpeed) {
  // A lubricant-fraction channel dipping to 0.85 once, at sample 700 of a 1 kHz record.
  std::vector<double> F(1000, 1.0), t(1000), f(1000);
  for (std::size_t k = 0; k < F.size(); ++k) {
    t[k] = 1e-3 * k;
    f[k] = 333.0 + 2667.0 * t[k];
    F[k] = 1.0 - 0.15 * std::exp(-0.01 * (double(k) - 700.0) * (double(k) - 700.0));
  }
  const ChannelExtremum m = channelMinimum(F, t, f);
  ASSERT_TRUE(m.found);
  EXPECT_EQ(m.index, 700u);
  EXPECT_DOUBLE_EQ(m.value, 0.85);
  EXPECT_DOUBLE_EQ(m.time, 0.7);
  EXPECT_NEAR(m.rotorSpeed, 333.0 + 2667.0 * 0.7, 1e-9);
  const auto r = ratio(std::vector<double>{1.0, 3.0}, std::vector<double>{4.0, 4.0});
  EXPECT_DOUBLE_EQ(r[1], 0.75);
}

}  // namespace
}  // namespace rotorsim
