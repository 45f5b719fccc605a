// The layout of one video frame (render/video/VideoFrame.h, FrameOverlay.h), CPU only:
// which figure is drawn, what the overlay bar says, and docs/architecture.md#figures's rule that numbers keep
// their place from frame to frame.
#include "render/video/VideoFrame.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "render/SyntheticData.h"
#include "render/video/FrameOverlay.h"

namespace rotorsim {
namespace {

const FontSet& fonts1080() {
  static const FontSet f(videoFrameDpi(1080));
  return f;
}

// In the scene's texts or its regions' (the waterfall is one).
const TextItem* findText(const Scene& s, const std::string& prefix) {
  for (const TextItem& t : s.texts)
    if (t.text.rfind(prefix, 0) == 0) return &t;
  for (const SceneRegion& r : s.regions)
    for (const TextItem& t : r.texts)
      if (t.text.rfind(prefix, 0) == 0) return &t;
  return nullptr;
}

bool hasText(const Scene& s, const std::string& prefix) { return findText(s, prefix) != nullptr; }

VideoFrameSpec spec(VideoFigure figure) {
  VideoFrameSpec s;
  s.figure = figure;
  s.startSpeed = 100;
  s.endSpeed = 1000;
  return s;
}

TEST(VideoFrame, FigureNamesRoundTrip) {
  for (const char* name : {"dashboard", "field", "surface", "orbit", "waterfall", "spectrogram", "eccentricity",
                           "ring-speed"}) {
    VideoFigure f{};
    ASSERT_TRUE(parseVideoFigure(name, f));
    EXPECT_STREQ(videoFigureName(f), name);
  }
  VideoFigure f{};
  EXPECT_FALSE(parseVideoFigure("cascade", f));
  EXPECT_EQ(videoFigureNames(), "dashboard, field, surface, orbit, waterfall, spectrogram, eccentricity, ring-speed");
}

TEST(VideoFrame, DpiScalesWithTheHeight) {
  EXPECT_DOUBLE_EQ(videoFrameDpi(1080), 144);  // DashboardFigure.h: 1920 x 1080 at 144 dpi
  EXPECT_DOUBLE_EQ(videoFrameDpi(720), 96);
}

TEST(VideoFrame, EachFigureDrawsItsOwnPanels) {
  const DashboardData d = dashboardExample(0.5);
  const Scene dash = buildVideoFrameScene(fonts1080(), d, spec(VideoFigure::Dashboard));
  const Scene field = buildVideoFrameScene(fonts1080(), d, spec(VideoFigure::Field));
  const Scene orbit = buildVideoFrameScene(fonts1080(), d, spec(VideoFigure::Orbit));
  for (const Scene* s : {&dash, &field, &orbit}) {
    EXPECT_EQ(s->width, 1920);
    EXPECT_EQ(s->height, 1080);
    EXPECT_EQ(s->samples, 1);  // video frames: feathered edges, no multisampling
  }
  EXPECT_TRUE(hasText(dash, "Waterfall so far"));
  EXPECT_TRUE(hasText(dash, "Current state"));
  EXPECT_FALSE(hasText(field, "Waterfall so far"));
  EXPECT_FALSE(hasText(orbit, "Waterfall so far"));
  // The field figure is two colour-mapped panels (p and F) plus their colour bars.
  EXPECT_GE(field.fields.size(), 2u);
  EXPECT_TRUE(orbit.fields.empty());
  EXPECT_TRUE(hasText(orbit, d.orbit.title.empty() ? "Orbits" : d.orbit.title));
}

TEST(VideoFrame, OverlayBarSaysTimeSpeedRingsFminAndModel) {
  const DashboardData d = dashboardExample(0.5);  // t = 2.5 s, rings "ring A", "ring B"
  const Scene field = buildVideoFrameScene(fonts1080(), d, spec(VideoFigure::Field));
  EXPECT_TRUE(hasText(field, "t = "));
  EXPECT_TRUE(hasText(field, "2.5000"));
  char speed[64];
  std::snprintf(speed, sizeof speed, "%.1f", d.rotorSpeed);
  EXPECT_TRUE(hasText(field, speed));
  EXPECT_TRUE(hasText(field, "ring A "));
  EXPECT_TRUE(hasText(field, "ring B "));
  EXPECT_TRUE(hasText(field, "F_min = "));
  std::snprintf(speed, sizeof speed, "%.3f", d.minFraction);
  EXPECT_TRUE(hasText(field, speed));
  EXPECT_TRUE(hasText(field, "two-phase"));
  EXPECT_TRUE(hasText(field, "100 Hz"));
  EXPECT_TRUE(hasText(field, "1000 Hz"));
  // Every overlay item sits in the bottom strip.
  const float strip = frameOverlayHeight(fonts1080());
  EXPECT_GT(findText(field, "t = ")->y, 1080 - strip);
  // The dashboard prints rings and F_min in its own panel, not twice.
  const Scene dash = buildVideoFrameScene(fonts1080(), d, spec(VideoFigure::Dashboard));
  EXPECT_FALSE(hasText(dash, "F_min = "));
  EXPECT_FALSE(hasText(dash, "ring A "));
  EXPECT_TRUE(hasText(dash, "t = "));
}

TEST(VideoFrame, ProgressIsTheSpeedsFractionOfTheRunUp) {
  // (f - f_start) / (f_end - f_start), clamped.
  EXPECT_DOUBLE_EQ(speedProgress(333, 333, 3000), 0.0);
  EXPECT_DOUBLE_EQ(speedProgress(1666.5, 333, 3000), 0.5);
  EXPECT_DOUBLE_EQ(speedProgress(3000, 333, 3000), 1.0);
  EXPECT_DOUBLE_EQ(speedProgress(3100, 333, 3000), 1.0);
  EXPECT_DOUBLE_EQ(speedProgress(100, 333, 3000), 0.0);
  EXPECT_DOUBLE_EQ(speedProgress(500, 500, 500), 0.0);  // empty range
}

TEST(VideoFrame, NothingMovesWhenTheNumbersGrowADigit) {
  // docs/architecture.md#figures: time and speed printed with fixed width so digits do not dance. A speed
  // that passes 1000 Hz and a time that passes 10 s gain a digit; what follows must stay.
  DashboardData a = dashboardExample(0.5), b = a;
  a.rotorSpeed = 987.6;
  a.time = 9.9;
  a.ringSpeeds = {412.3, 98.7};
  b.rotorSpeed = 1234.5;
  b.time = 10.1;
  b.ringSpeeds = {1002.3, 1001.7};
  const Scene sa = buildVideoFrameScene(fonts1080(), a, spec(VideoFigure::Orbit));
  const Scene sb = buildVideoFrameScene(fonts1080(), b, spec(VideoFigure::Orbit));
  for (const char* anchor : {"f = ", " Hz", "100 Hz", "1000 Hz", "ring A ", "ring B ", "F_min = "}) {
    ASSERT_NE(findText(sa, anchor), nullptr) << anchor;
    EXPECT_FLOAT_EQ(findText(sa, anchor)->x, findText(sb, anchor)->x) << anchor;
  }
  // Numbers are right-aligned at a fixed place: the right edge stays, whatever the digits.
  EXPECT_FLOAT_EQ(findText(sa, "987.6")->x, findText(sb, "1234.5")->x);
  EXPECT_EQ(findText(sa, "987.6")->alignX, 1.0f);
}

}  // namespace
}  // namespace rotorsim
