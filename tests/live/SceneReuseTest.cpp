// A live frame whose figure is unchanged reuses the kept pixels of its scene and draws only
// the panel over them (Renderer::render with sameScene, app/live/LiveSession.cpp). The
// picture must be the one a full redraw gives, byte for byte: the same scene, the same panel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "app/live/LivePanel.h"
#include "render/Renderer.h"
#include "render/SyntheticData.h"
#include "render/video/VideoFrame.h"

namespace rotorsim::app {
namespace {

// A dashboard frame of the paper's run-up (333 -> 3000 Hz) at width x height.
VideoFrameSpec paperFrameSpec(int width, int height) {
  VideoFrameSpec spec;
  spec.width = width;
  spec.height = height;
  spec.startSpeed = 333;
  spec.endSpeed = 3000;
  return spec;
}

TEST(SceneReuse, PanelOverTheKeptSceneEqualsAFullRedraw) {
  Renderer renderer(ContextBackend::Auto, 4);  // as the live render thread makes it
  LivePanel panel;
  const DashboardData d = dashboardExample(0.6);
  const VideoFrameSpec spec = paperFrameSpec(960, 540);
  const Scene scene = buildVideoFrameScene(renderer.fonts(videoFrameDpi(spec.height)), d, spec);
  PanelView view;
  view.time = d.time;
  view.model = view.nextModel = "two-phase";
  InputFrame pointer;
  pointer.mouseX = 700;
  pointer.mouseY = 100;

  Image first, reused, full;
  panel.frame(pointer, spec.width, spec.height, 1.0 / 30, view);
  renderer.render(scene, panel.overlay(), first);
  // The panel changes (paused, a message, a read-out beside the pointer), the scene does not.
  view.paused = true;
  view.message = "wrote snapshot-1.png";
  view.readout = "p = 0.345 MPa (3.45 bar)";
  panel.frame(pointer, spec.width, spec.height, 1.0 / 30, view);
  renderer.render(scene, panel.overlay(), reused, true);
  renderer.render(scene, panel.overlay(), full, false);
  ASSERT_EQ(reused.width, full.width);
  ASSERT_EQ(reused.height, full.height);
  EXPECT_TRUE(reused.rgba == full.rgba);
  EXPECT_FALSE(reused.rgba == first.rgba);  // the panel's change is in the picture
}

// While the run-up computes, every frame has a new scene but the waterfall changes only when a
// slice arrives: its kept pixels go under the new frame's other layers and the panel, and the
// frame is the one a renderer that keeps nothing draws (render/RegionCache.h).
TEST(SceneReuse, KeptWaterfallUnderANewSceneAndThePanelEqualsAFullRedraw) {
  Renderer renderer(ContextBackend::Auto, 4), other(ContextBackend::Auto, 4);
  LivePanel panel;
  DashboardData d = dashboardExample(0.6);
  const VideoFrameSpec spec = paperFrameSpec(1280, 720);
  PanelView view;
  view.model = view.nextModel = "two-phase";
  InputFrame pointer;
  pointer.mouseX = 900;
  pointer.mouseY = 200;
  Image frame, expected;
  for (int k = 0; k < 3; ++k) {
    d.time += 1e-3;  // the values, fields and orbits move; the waterfall stays
    d.rotorSpeed += 0.4;
    view.time = d.time;
    view.rotorSpeed = d.rotorSpeed;
    const Scene scene = buildVideoFrameScene(renderer.fonts(videoFrameDpi(spec.height)), d, spec);
    panel.frame(pointer, spec.width, spec.height, 1.0 / 30, view);
    renderer.render(scene, panel.overlay(), frame, false);
    EXPECT_EQ(renderer.lastTimes().regionsReused, k > 0 ? 1 : 0);
    Scene flat = scene;  // the same picture without regions: nothing kept
    for (SceneRegion& r : flat.regions) {
      flat.canvas.vertices.insert(flat.canvas.vertices.end(), r.canvas.vertices.begin(), r.canvas.vertices.end());
      flat.texts.insert(flat.texts.end(), r.texts.begin(), r.texts.end());
    }
    flat.regions.clear();
    other.render(flat, panel.overlay(), expected, false);
    ASSERT_EQ(frame.width, expected.width);
    EXPECT_TRUE(frame.rgba == expected.rgba) << "frame " << k;
  }
}

// The panel is kept as a layer and only its changed rectangle drawn again (render/OverlayLayer.h).
// Frame after frame (the time moving, a read-out appearing, paused with a message), the
// picture is the one a renderer drawing the whole layer afresh gives, byte for byte, and the
// panel drawn straight onto the scene to within the rounding of the blends.
TEST(SceneReuse, PanelLayerRedrawnWhereItChangedEqualsAFreshOne) {
  Renderer renderer(ContextBackend::Auto, 4);
  LivePanel panel;
  const DashboardData d = dashboardExample(0.6);
  const VideoFrameSpec spec = paperFrameSpec(1280, 720);
  const Scene scene = buildVideoFrameScene(renderer.fonts(videoFrameDpi(spec.height)), d, spec);
  PanelView view;
  view.model = view.nextModel = "two-phase";
  view.films = {"B1.inner", "B1.outer", "B2.inner", "B2.outer"};
  view.status = "running";
  view.rotorSpeed = 400;  // three digits throughout: the same number of glyphs
  InputFrame pointer;
  pointer.mouseX = 900;
  pointer.mouseY = 200;
  for (int k = 0; k < 3; ++k) panel.frame(pointer, spec.width, spec.height, 1.0 / 30, view);  // settled size
  Image frame, fresh, straight;
  renderer.render(scene, panel.overlay(), frame);
  const double whole = renderer.lastTimes().overlayRedrawnPx;
  EXPECT_GT(whole, 0);
  for (int k = 0; k < 5; ++k) {
    view.time += 1.234e-3;
    view.rotorSpeed += 7;
    if (k == 2) view.readout = "p = 0.345 MPa (3.45 bar)";
    if (k == 3) view.paused = true, view.message = "wrote snapshot-1.png";
    panel.frame(pointer, spec.width, spec.height, 1.0 / 30, view);
    renderer.render(scene, panel.overlay(), frame, true);
    const double redrawn = renderer.lastTimes().overlayRedrawnPx;
    if (k < 2) {  // only the time line changed
      EXPECT_GT(redrawn, 0) << k;
      EXPECT_LT(redrawn, 0.25 * whole) << k;
    }
    Renderer other(ContextBackend::Auto, 4);  // its layer drawn whole
    other.render(scene, panel.overlay(), fresh);
    ASSERT_EQ(frame.rgba.size(), fresh.rgba.size());
    EXPECT_TRUE(frame.rgba == fresh.rgba) << "frame " << k;
    ImGuiOverlay direct = panel.overlay();
    direct.layered = false;
    other.render(scene, direct, straight);
    int worst = 0;
    std::size_t off = 0;
    for (std::size_t i = 0; i < frame.rgba.size(); ++i) {
      const int e = std::abs(int(frame.rgba[i]) - int(straight.rgba[i]));
      worst = std::max(worst, e);
      off += e > 1;
    }
    EXPECT_LE(worst, 2) << "frame " << k;
    EXPECT_LT(off, frame.rgba.size() / 1000) << "frame " << k;
    if (k == 0) std::printf("layered against straight: at most %d levels, %zu channel values off by > 1\n", worst, off);
  }
  // Nothing changed: nothing drawn again, the same picture.
  const Image before = frame;
  renderer.render(scene, panel.overlay(), frame, true);
  EXPECT_EQ(renderer.lastTimes().overlayRedrawnPx, 0);
  EXPECT_TRUE(frame.rgba == before.rgba);
}

}  // namespace
}  // namespace rotorsim::app
