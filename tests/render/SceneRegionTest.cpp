// Scene regions (render/SceneRegion.h) and the Renderer's kept region pixels
// (render/RegionCache.h): the dashboard's waterfall is drawn apart from the rest of the frame
// and, while its content stays the same, copied from the last frame instead of drawn. The
// pictures must be those of one canvas, and kept pixels those a fresh draw gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "render/DashboardFigure.h"
#include "render/Renderer.h"
#include "render/SceneRegion.h"
#include "render/SyntheticData.h"
#include "render/video/VideoFrame.h"

namespace rotorsim {
namespace {

// The same picture without regions: each region's triangles and texts on top of the scene's.
Scene flattened(Scene s) {
  for (SceneRegion& r : s.regions) {
    s.canvas.vertices.insert(s.canvas.vertices.end(), r.canvas.vertices.begin(), r.canvas.vertices.end());
    s.texts.insert(s.texts.end(), r.texts.begin(), r.texts.end());
  }
  s.regions.clear();
  return s;
}

std::size_t differing(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return std::size_t(-1);
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.rgba.size(); k += 4)
    n += !std::equal(&a.rgba[k], &a.rgba[k] + 4, &b.rgba[k]);
  return n;
}

VideoFrameSpec liveSpec(VideoFigure figure = VideoFigure::Dashboard) {
  VideoFrameSpec spec;  // as `rotorsim live` draws for a 1280 x 720 page
  spec.width = 1280;
  spec.height = 720;
  spec.figure = figure;
  spec.startSpeed = 333;
  spec.endSpeed = 3000;
  return spec;
}

TEST(SceneRegion, TheDashboardsWaterfallIsARegionOfCanvasAndText) {
  Renderer renderer(ContextBackend::Auto, 4);
  const Scene s = buildVideoFrameScene(renderer.fonts(videoFrameDpi(720)), dashboardExample(0.7), liveSpec());
  ASSERT_EQ(s.regions.size(), 1u);
  const SceneRegion& r = s.regions.front();
  EXPECT_GT(r.canvas.vertices.size(), s.canvas.vertices.size() / 2);  // most of the frame's triangles
  EXPECT_TRUE(std::any_of(r.texts.begin(), r.texts.end(), [](const TextItem& t) { return t.text == "Waterfall so far"; }));
  EXPECT_EQ(r.rect.x0, 0);
  EXPECT_GT(r.rect.y0, 300);
  EXPECT_EQ(s.waterfalls.size(), 1u);  // its read-out stays the scene's
  Scene bad;
  EXPECT_THROW(drawAsRegion(bad, {0, 0, 10, 10}, [](Scene& part) { part.fields.emplace_back(); }), std::logic_error);
}

// Nothing else draws into the waterfall's rectangle and the waterfall nothing outside it: the
// frame is the one its triangles and texts give in one canvas, byte for byte, single-sampled
// (live frames, video) and multisampled (the dashboard figure at print resolution).
TEST(SceneRegion, TheDashboardIsThePictureOfOneCanvas) {
  Renderer renderer(ContextBackend::Auto, 4);
  for (double at : {0.2, 0.7, 1.0}) {
    const DashboardData d = dashboardExample(at);
    const Scene video = buildVideoFrameScene(renderer.fonts(videoFrameDpi(720)), d, liveSpec());
    const Image regions = renderer.render(video), oneCanvas = renderer.render(flattened(video));
    EXPECT_EQ(differing(regions, oneCanvas), 0u) << "video frame at " << at;

    DashboardOptions o;
    o.width = 960;
    o.height = 540;
    o.dpi = 72;
    o.multisample = true;
    const Scene print = buildDashboardScene(renderer.fonts(o.dpi), d, o);
    ASSERT_EQ(print.samples, 4);
    EXPECT_EQ(differing(renderer.render(print), renderer.render(flattened(print))), 0u) << "figure at " << at;
  }
  const Scene alone =
      buildVideoFrameScene(renderer.fonts(videoFrameDpi(720)), dashboardExample(0.7), liveSpec(VideoFigure::Waterfall));
  ASSERT_EQ(alone.regions.size(), 1u);
  EXPECT_EQ(differing(renderer.render(alone), renderer.render(flattened(alone))), 0u) << "waterfall figure";
}

// Frames of one renderer, as the live session draws them: the waterfall's pixels are kept
// while its content stays, and every frame equals what another renderer draws from its scene
// in one canvas.
TEST(RegionCache, KeptPixelsAreThoseOfAFreshDrawAndChangeWithTheData) {
  Renderer live(ContextBackend::Auto, 4), fresh(ContextBackend::Auto, 4);
  const FontSet& fonts = live.fonts(videoFrameDpi(720));
  DashboardData d = dashboardExample(0.7);
  auto frame = [&](const DashboardData& data, Image& out) {
    const Scene s = buildVideoFrameScene(fonts, data, liveSpec());
    live.render(s, out);
    // Without regions the other renderer keeps nothing (and the picture is the same: above).
    const Image expected = fresh.render(flattened(buildVideoFrameScene(fresh.fonts(videoFrameDpi(720)), data, liveSpec())));
    EXPECT_EQ(differing(out, expected), 0u);
    return live.lastTimes();
  };
  Image first, image;
  RenderTimes t = frame(d, first);
  EXPECT_EQ(t.regionsDrawn, 1);
  EXPECT_EQ(t.regionsReused, 0);

  // A later instant with the same waterfall (the fields, orbits and values move): kept.
  d.time += 1e-3;
  d.rotorSpeed += 0.5;
  d.film.pressure.front() *= 2;
  t = frame(d, image);
  EXPECT_EQ(t.regionsDrawn, 0);
  EXPECT_EQ(t.regionsReused, 1);
  EXPECT_GT(differing(image, first), 0u);

  // One amplitude of the waterfall changes: drawn again, and the picture shows it.
  const Image before = image;
  d.waterfall.amplitude[d.waterfall.amplitude.size() / 2] *= 1.5;
  t = frame(d, image);
  EXPECT_EQ(t.regionsDrawn, 1);
  EXPECT_EQ(t.regionsReused, 0);
  EXPECT_GT(differing(image, before), 0u);
  t = frame(d, image);
  EXPECT_EQ(t.regionsReused, 1);

  // Another frame size: nothing kept for it yet.
  Image small;
  VideoFrameSpec spec = liveSpec();
  spec.width = 960;
  spec.height = 540;
  live.render(buildVideoFrameScene(live.fonts(videoFrameDpi(540)), d, spec), small);
  EXPECT_EQ(live.lastTimes().regionsDrawn, 1);
  // Multisampled scenes are never kept (a resolve cannot be undone).
  DashboardOptions o;
  o.width = 960;
  o.height = 540;
  o.multisample = true;
  const Scene print = buildDashboardScene(live.fonts(o.dpi), d, o);
  live.render(print, small);
  live.render(print, small);
  EXPECT_EQ(live.lastTimes().regionsDrawn, 1);
  EXPECT_EQ(live.lastTimes().regionsReused, 0);
}

}  // namespace
}  // namespace rotorsim
