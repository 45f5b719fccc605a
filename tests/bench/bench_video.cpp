// The run-up video's cost per 1920 x 1080 frame on the render thread: drawing the dashboard
// with its overlay bar (render/video/VideoFrame.h) and encoding it (H.264, CRF 18) through
// render/video/VideoEncoder, per x264 preset and thread count.
//   build/bin/bench_video --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Times are wall-clock (x264 works on threads of its own). The frames are 30 distinct
// dashboards of the synthetic run-up, cycled, so the encoder sees motion, not a still.
// Medians of 5 on the shared 2-core machine (load ~4), 2026-12-12, wall (CPU of this thread):
//   render                 23.8 ms (5.7; llvmpipe rasterises on threads of its own)
//   encode, 1 x264 thread: ultrafast 9.5 (7.4), veryfast 19.7 (14.6), faster 31.1 (21.1),
//                          fast 31.9 (22.5), medium 21.3 (21.1); files 2.90 / 1.11 / 1.10 /
//                          1.12 / 1.07 MB for 120 frames
//   render + encode:       veryfast 34.8 ms, medium 51.9 ms
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "render/SyntheticData.h"
#include "render/video/VideoEncoder.h"
#include "render/video/VideoFrame.h"

namespace rotorsim {
namespace {

constexpr int kDistinct = 30;

Renderer& renderer() {
  static Renderer r(ContextBackend::Auto, 1);  // as the render thread makes it
  return r;
}

VideoFrameSpec fullHd() {
  VideoFrameSpec s;
  const SpectrumMap full = runUpSpectrum(60, 200, 1000);
  s.startSpeed = full.speed.front();
  s.endSpeed = full.speed.back();
  return s;
}

const std::vector<DashboardData>& runUp() {
  static const std::vector<DashboardData> d = [] {
    std::vector<DashboardData> v;
    for (int k = 0; k < kDistinct; ++k) v.push_back(dashboardExample(double(k) / (kDistinct - 1)));
    return v;
  }();
  return d;
}

const std::vector<Image>& renderedRunUp() {
  static const std::vector<Image> frames = [] {
    std::vector<Image> v(kDistinct);
    for (int k = 0; k < kDistinct; ++k) renderVideoFrame(renderer(), runUp()[k], fullHd(), v[k]);
    return v;
  }();
  return frames;
}

std::string scratchVideo() {
  return (std::filesystem::temp_directory_path() / ("rotorsim-bench-" + std::to_string(::getpid()) + ".mp4")).string();
}

// Layout + draw + read-back of one frame (figure + overlay).
void BM_RenderFrame1080p(benchmark::State& state) {
  Image frame;
  renderVideoFrame(renderer(), runUp()[0], fullHd(), frame);  // warm-up: llvmpipe compiles shaders
  long k = 0;
  for (auto _ : state) {
    renderVideoFrame(renderer(), runUp()[k++ % kDistinct], fullHd(), frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
}
BENCHMARK(BM_RenderFrame1080p)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

const char* const kPresetsMeasured[] = {"ultrafast", "veryfast", "faster", "fast", "medium"};

// RGBA -> yuv420p + libx264 + mp4 muxing per frame, at CRF 18. Arguments: preset index
// into kPresetsMeasured, x264 threads (0 = x264's choice). The flush at the end is
// included, spread over the frames.
void BM_EncodeFrame1080p(benchmark::State& state) {
  const std::vector<Image>& frames = renderedRunUp();
  const std::string path = scratchVideo();
  VideoEncoderOptions o;
  o.crf = 18;
  o.preset = kPresetsMeasured[state.range(0)];
  o.threads = int(state.range(1));
  long n = 0;
  {
    VideoEncoder encoder(path, o);
    encoder.begin(1920, 1080, 30);
    for (auto _ : state) encoder.writeFrame(frames[n++ % kDistinct]);
    encoder.finish();
  }
  state.counters["MB"] = double(std::filesystem::file_size(path)) / 1e6;
  state.counters["kbit/s"] = benchmark::Counter(std::filesystem::file_size(path) * 8.0 / 1e3 * 30 / double(n));
  state.SetLabel(std::string(o.preset) + ", threads " + std::to_string(o.threads));
  std::filesystem::remove(path);
}
BENCHMARK(BM_EncodeFrame1080p)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(120);

// What the render thread does per frame: render, then encode (medium and veryfast).
void BM_RenderAndEncodeFrame1080p(benchmark::State& state) {
  const std::string path = scratchVideo();
  VideoEncoderOptions o;
  o.preset = kPresetsMeasured[state.range(0)];
  Image frame;
  renderVideoFrame(renderer(), runUp()[0], fullHd(), frame);
  long k = 0;
  {
    VideoEncoder encoder(path, o);
    encoder.begin(1920, 1080, 30);
    for (auto _ : state) {
      renderVideoFrame(renderer(), runUp()[k++ % kDistinct], fullHd(), frame);
      encoder.writeFrame(frame);
    }
    encoder.finish();
  }
  state.SetLabel(o.preset);
  std::filesystem::remove(path);
}
BENCHMARK(BM_RenderAndEncodeFrame1080p)->Arg(4)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(120);

}  // namespace
}  // namespace rotorsim

BENCHMARK_MAIN();
