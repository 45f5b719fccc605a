// The run-up video's cost per frame: the 1920 x 1080 dashboard (field, orbit, waterfall so
// far, current values) laid out, drawn on OSMesa/llvmpipe and read back. Goal < 25 ms.
//   build/bin/bench_render --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// The Renderer (context, shaders, font atlas) is made once, as the render thread does.
#include <utility>
#include <benchmark/benchmark.h>

#include "render/DashboardFigure.h"
#include "render/SyntheticData.h"

namespace rotorsim {
namespace {

Renderer& renderer() {
  static Renderer r;  // one render "thread" for the whole program
  return r;
}

// Layout + draw + multisample resolve + read-back (+ row flip): one video frame.
void BM_DashboardFrame(benchmark::State& state) {
  const DashboardData data = dashboardExample(0.7);
  const DashboardOptions options;
  Image frame;
  renderDashboard(renderer(), data, options, frame);  // warm-up: llvmpipe compiles shaders
  for (auto _ : state) {
    renderDashboard(renderer(), data, options, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  state.counters["px"] = double(frame.width) * frame.height;
}
BENCHMARK(BM_DashboardFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same frame with 4x multisampling instead of feathered lines (the print path): the
// price of llvmpipe's multisample rasterisation and resolve at 1080p.
void BM_DashboardFrameMultisampled(benchmark::State& state) {
  const DashboardData data = dashboardExample(0.7);
  DashboardOptions options;
  options.multisample = true;
  Image frame;
  renderDashboard(renderer(), data, options, frame);
  for (auto _ : state) {
    renderDashboard(renderer(), data, options, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
}
BENCHMARK(BM_DashboardFrameMultisampled)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The CPU part alone: building the Scene (ticks, contours, polylines, text items).
void BM_DashboardLayout(benchmark::State& state) {
  const DashboardData data = dashboardExample(0.7);
  const DashboardOptions options;
  const FontSet& fonts = renderer().fonts(options.dpi);
  for (auto _ : state) {
    Scene s = buildDashboardScene(fonts, data, options);
    benchmark::DoNotOptimize(s.canvas.vertices.data());
  }
}
BENCHMARK(BM_DashboardLayout)->Unit(benchmark::kMillisecond);

// The scene with its regions (the waterfall) drawn in the main canvas: the same picture,
// nothing the Renderer could keep from the frame before.
Scene withoutRegions(Scene s) {
  for (SceneRegion& r : s.regions) {
    s.canvas.vertices.insert(s.canvas.vertices.end(), r.canvas.vertices.begin(), r.canvas.vertices.end());
    s.texts.insert(s.texts.end(), r.texts.begin(), r.texts.end());
  }
  s.regions.clear();
  return s;
}

// Draws a prepared dashboard scene and reads it back, without the layout, in a loop.
void drawDashboard(benchmark::State& state, bool keepRegions) {
  const DashboardData data = dashboardExample(0.7);
  const DashboardOptions options;
  Scene s = buildDashboardScene(renderer().fonts(options.dpi), data, options);
  if (!keepRegions) s = withoutRegions(std::move(s));
  Image frame;
  renderer().render(s, frame);
  for (auto _ : state) {
    renderer().render(s, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
}

// Everything drawn.
void BM_DashboardDrawAndReadBack(benchmark::State& state) { drawDashboard(state, false); }
BENCHMARK(BM_DashboardDrawAndReadBack)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same while the waterfall has not changed (a live frame between two slices): its
// pixels are copied from the frame before (render/RegionCache.h).
void BM_DashboardDrawWaterfallKept(benchmark::State& state) { drawDashboard(state, true); }
BENCHMARK(BM_DashboardDrawWaterfallKept)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace rotorsim

BENCHMARK_MAIN();
