// A live frame whose figure is unchanged reuses the kept pixels of its scene and draws only
// the panel over them (Renderer::render with sameScene, app/live/LiveSession.cpp). The
// picture must be the one a full redraw gives, byte for byte: the same scene, the same panel.
#include <gtest/gtest.h>

#include "app/live/LivePanel.h"
#include "render/Renderer.h"
#include "render/SyntheticData.h"
#include "render/video/VideoFrame.h"

namespace rotorsim::app {
namespace {

TEST(SceneReuse, PanelOverTheKeptSceneEqualsAFullRedraw) {
  Renderer renderer(ContextBackend::Auto, 4);  // as the live render thread makes it
  LivePanel panel;
  const DashboardData d = dashboardExample(0.6);
  VideoFrameSpec spec;
  spec.width = 960;
  spec.height = 540;
  spec.startSpeed = 333;
  spec.endSpeed = 3000;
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
  VideoFrameSpec spec;
  spec.width = 1280;
  spec.height = 720;
  spec.startSpeed = 333;
  spec.endSpeed = 3000;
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

}  // namespace
}  // namespace rotorsim::app
