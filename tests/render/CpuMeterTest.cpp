// CpuMeter (render/CpuMeter.h): the calling thread's CPU, and that of named helper threads
// (llvmpipe's rasterisers in the live session), each counted where it is spent.
#include <gtest/gtest.h>

#include <pthread.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "render/CpuMeter.h"
#include "render/Renderer.h"

namespace rotorsim {
namespace {

// Busy for `seconds` of wall time.
void spin(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  volatile double x = 1;
  while (std::chrono::steady_clock::now() < end) x = x * 1.0000001 + 1e-9;
}

TEST(CpuMeter, CountsTheCallingThreadAndTheNamedHelpersApart) {
  std::atomic<int> phase{0};  // 0: helpers start, 1: named ones spin, 2: done
  std::atomic<int> named{0};
  auto helper = [&](const char* name, bool spins) {
    pthread_setname_np(pthread_self(), name);
    named.fetch_add(1);
    while (phase.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (spins) spin(0.15);
    while (phase.load() < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  };
  std::thread a(helper, "cpumtest-0", true), b(helper, "cpumtest-1", true), c(helper, "other-spin", false);
  while (named.load() < 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const CpuMeter meter("cpumtest");
  EXPECT_EQ(meter.helperCount(), 2);

  const CpuSample t0 = meter.now();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // sleeping costs no CPU
  const CpuSample t1 = meter.now();
  phase.store(1);
  spin(0.1);  // meanwhile both named helpers spin for 0.15 s
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const CpuSample t2 = meter.now();
  phase.store(2);
  a.join();
  b.join();
  c.join();

  EXPECT_GE(t1.wall - t0.wall, 0.05);
  EXPECT_LT(t1.thread - t0.thread, 0.01);
  EXPECT_LT(t1.helpers - t0.helpers, 0.01);
  // On a loaded machine a spinning thread gets less CPU than wall time, never more.
  EXPECT_GT(t2.thread - t1.thread, 0.02);
  EXPECT_LT(t2.thread - t1.thread, 0.11);
  EXPECT_GT(t2.helpers - t1.helpers, 0.04);
  EXPECT_LT(t2.helpers - t1.helpers, 0.31);
}

TEST(CpuMeter, RendererAccountsForEveryPartOfAFrame) {
  Renderer renderer(ContextBackend::Auto, 1);
  Scene s;
  s.width = 320;
  s.height = 200;
  s.samples = 1;
  s.canvas.fillRect(10, 10, 300, 190, {0, 60, 120, 255});
  Image out;
  renderer.render(s, out);
  const RenderTimes& t = renderer.lastTimes();
  EXPECT_GT(t.scene.wall, 0);
  EXPECT_GT(t.scene.thread, 0);
  EXPECT_GE(t.scene.rasterisers, 0);
  EXPECT_EQ(t.overlay.wall, 0);  // no overlay
  EXPECT_GT(t.readback.wall, 0);
  EXPECT_DOUBLE_EQ(t.draw(), t.scene.wall);
}

}  // namespace
}  // namespace rotorsim
