// Heckbert's nice-number labelling, checked against the algorithm's worked arithmetic
// (P. S. Heckbert, "Nice numbers for graph labels", Graphics Gems, 1990): every expected
// value below is that paper's procedure done by hand, shown in the comment.
#include <gtest/gtest.h>

#include "render/NiceTicks.h"

namespace rotorsim {
namespace {

TEST(NiceTicks, NiceNumberRoundsToOneTwoFive) {
  EXPECT_DOUBLE_EQ(niceNumber(2.75, false), 5.0);   // ceiling: 2 < 2.75 <= 5
  EXPECT_DOUBLE_EQ(niceNumber(1.25, true), 1.0);    // nearest: 1.25 < 1.5 -> 1
  EXPECT_DOUBLE_EQ(niceNumber(0.0042, true), 0.005);  // 4.2 < 7 -> 5, x 10^-3
  EXPECT_DOUBLE_EQ(niceNumber(438, false), 500.0);  // 4.38 <= 5 -> 5, x 10^2
  EXPECT_DOUBLE_EQ(niceNumber(8.0, true), 10.0);    // 8 >= 7 -> 10
}

TEST(NiceTicks, LooseLabelsOfHeckbertsProcedure) {
  // range = nice(438, ceil) = 500; d = nice(500/4, round) = 100; 100 .. 600.
  Ticks t = looseTicks(105, 543, 5);
  EXPECT_DOUBLE_EQ(t.step, 100);
  EXPECT_DOUBLE_EQ(t.axisMin, 100);
  EXPECT_DOUBLE_EQ(t.axisMax, 600);
  ASSERT_EQ(t.values.size(), 6u);
  EXPECT_EQ(t.labels.front(), "100");
  EXPECT_EQ(t.labels.back(), "600");
  EXPECT_EQ(t.decimals, 0);

  // range = nice(2.75) = 5; d = nice(1.25, round) = 1; floor(-0.37) = -1 .. ceil(2.38) = 3.
  t = looseTicks(-0.37, 2.38, 5);
  EXPECT_DOUBLE_EQ(t.axisMin, -1);
  EXPECT_DOUBLE_EQ(t.axisMax, 3);
  ASSERT_EQ(t.values.size(), 5u);
  EXPECT_EQ(t.labels[0], "\u22121");  // typographic minus
  EXPECT_EQ(t.labels[1], "0");

  // range = nice(1) = 1; d = nice(0.25, round) = 0.2 (2.5 < 3 -> 2): 0, 0.2, ..., 1.0, one decimal.
  t = looseTicks(0, 1, 5);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  ASSERT_EQ(t.values.size(), 6u);
  EXPECT_EQ(t.decimals, 1);
  EXPECT_EQ(t.labels[3], "0.6");  // index-based values: no 0.6000000000000001
  EXPECT_DOUBLE_EQ(t.values[3], 3 * 0.2);
}

TEST(NiceTicks, TightKeepsTheRangeAndOnlyInsideTicks) {
  // range = nice(0.74) = 1; d = nice(0.25, round) = 0.2; inside [0.13, 0.87]: 0.2 .. 0.8.
  const Ticks t = tightTicks(0.13, 0.87, 5);
  EXPECT_DOUBLE_EQ(t.axisMin, 0.13);
  EXPECT_DOUBLE_EQ(t.axisMax, 0.87);
  ASSERT_EQ(t.values.size(), 4u);
  EXPECT_DOUBLE_EQ(t.values.front(), 0.2);
  EXPECT_DOUBLE_EQ(t.values.back(), 0.8);
}

TEST(NiceTicks, StepTicksForAngles) {
  const Ticks t = stepTicks(0, 360, 60);
  ASSERT_EQ(t.values.size(), 7u);
  EXPECT_EQ(t.labels.back(), "360");
}

TEST(NiceTicks, DegenerateRangeStillGivesTicks) {
  const Ticks t = looseTicks(5, 5, 5);  // opened to [2.5, 7.5] before labelling
  EXPECT_LT(t.axisMin, 5);
  EXPECT_GT(t.axisMax, 5);
  EXPECT_GE(t.values.size(), 2u);
}

TEST(NiceTicks, FormatNeverPrintsNegativeZero) {
  EXPECT_EQ(formatTick(-0.0001, 2), "0.00");
  EXPECT_EQ(formatTick(-1.5, 1), "\u22121.5");
  EXPECT_EQ(formatTick(2.25, 1), "2.2");  // printf rounds half to even in binary: 2.25 is exact
}

}  // namespace
}  // namespace rotorsim
