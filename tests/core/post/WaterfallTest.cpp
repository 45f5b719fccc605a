// Short-time spectra of run-ups: window rule, amplitude calibration, Parseval, whirl sign.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "core/post/SpectralPeak.h"
#include "core/post/Waterfall.h"

namespace rotorsim {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> linearRamp(double f0, double f1, double duration, double fs) {
  const std::size_t n = static_cast<std::size_t>(duration * fs);
  std::vector<double> f(n);
  for (std::size_t k = 0; k < n; ++k) f[k] = f0 + (f1 - f0) * (static_cast<double>(k) / fs) / duration;
  return f;
}

TEST(Waterfall, WindowRuleForThePapersRunUps) {
  // Simulated run-up, paper Sect. 3: 333 -> 3000 Hz in 5 s, r = 2667/5 = 533.4 Hz/s.
  // T_chirp = 1/sqrt(r) = 43.3 ms, T_res = 1/(0.1*333) = 30.0 ms, T_speed = 0.05*333/r =
  // 31.21 ms: the speed limit decides, N = floor(0.03121 * 20000) = 624 samples.
  const double fs = 20000.0;
  const auto sim = linearRamp(333.0, 3000.0, 5.0, fs);
  const WaterfallWindow w = chooseWaterfallWindow(sim, fs);
  EXPECT_NEAR(w.rampRate, 533.4, 0.2);  // 0.2: the ramp's last sample is 1/fs short of 5 s
  EXPECT_EQ(w.rule, "speed");
  EXPECT_EQ(w.length, 624u);
  EXPECT_EQ(w.hop, 156u);
  EXPECT_FALSE(w.speedChangeExceeded);
  EXPECT_LE(w.speedChangePerWindow, 0.05 * 333.0);
  EXPECT_LE(w.binWidth, 0.1 * 333.0 * 1.07);  // floor() to whole samples widens bins < 7 %
  // The measured run-up: same speeds in 100 s, r = 26.67 Hz/s: T_chirp = 193.6 ms lies
  // between T_res = 30 ms and T_speed = 624 ms, so the chirp balance decides.
  const double fsm = 10000.0;
  const auto meas = linearRamp(333.0, 3000.0, 100.0, fsm);
  const WaterfallWindow m = chooseWaterfallWindow(meas, fsm);
  EXPECT_EQ(m.rule, "chirp");
  EXPECT_NEAR(m.duration, 1.0 / std::sqrt(26.67), 1.0 / fsm + 1e-4);
}

TEST(Waterfall, PureToneReadsItsAmplitude) {
  // A 2.5 um sinusoid at constant speed; 20 kHz, fixed 50 ms window: N = 1000, 20 Hz bins.
  const double fs = 20000.0, A = 2.5e-6;
  WaterfallParams p;
  p.fixedWindow = 0.05;
  const std::vector<double> speed(20000, 500.0);
  auto tone = [&](double f) {
    std::vector<double> x(speed.size());
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = A * std::cos(2 * kPi * f * k / fs + 0.3);
    return computeWaterfall(x, speed, fs, p);
  };
  // On a bin (440 Hz = bin 22): the coherent-gain correction alone gives 2.5 um.
  const Waterfall on = tone(440.0);
  EXPECT_NEAR(on.slice(3)[22], 2.5, 1e-9);
  // Half-way between bins (430 Hz = bin 21.5): the raw bin shows Hann's scalloping loss of
  // 1.42 dB (F. J. Harris, Proc. IEEE 66 (1978) 51, Table 1): 2.5 * 10^(-1.42/20) = 2.123 um.
  const Waterfall half = tone(430.0);
  EXPECT_NEAR(half.slice(3)[21], 2.123, 0.003);
  // Anywhere: the interpolated peak reads the amplitude within 1 % and the frequency
  // within 5 % of a bin (the brief's requirement; Grandke 1983 is exact for a pure tone).
  for (double f : {430.0, 437.3, 1234.5, 2999.9}) {
    const Waterfall w = tone(f);
    const SpectralPeak pk = hannPeak(w.slice(5), w.bins(), 0.0, w.window.binWidth, 5, w.bins() - 1);
    EXPECT_NEAR(pk.amplitude, 2.5, 0.025) << f;
    EXPECT_NEAR(pk.frequency, f, 0.05 * w.window.binWidth) << f;
  }
}

TEST(Waterfall, ParsevalHoldsPerSlice) {
  // DFT Parseval: sum_k |X_k|^2 = N sum_n |w_n z_n|^2. With the amplitude scaling undone,
  // every slice's spectrum must carry exactly the windowed signal's energy (no bin lost in
  // the one-sided folding or the full-spectrum reordering).
  const double fs = 5000.0;
  WaterfallParams p;
  p.fixedWindow = 0.0206;  // N = 103: odd, so the odd-length paths are covered too
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1e-6);
  std::vector<double> x(2000), y(2000), speed(2000, 400.0);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = g(rng), y[k] = g(rng);
  for (bool full : {false, true}) {
    const Waterfall w = full ? computeFullSpectrumWaterfall(x, y, speed, fs, p)
                             : computeWaterfall(x, speed, fs, p);
    const std::size_t n = w.window.length;
    ASSERT_EQ(n, 103u);
    const double wsum = w.window.coherentGain * n;
    for (std::size_t s = 0; s < w.slices(); s += 7) {
      double time = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        const double wk = 0.5 - 0.5 * std::cos(2 * kPi * k / n);
        const double zx = wk * x[w.sliceStart[s] + k], zy = full ? wk * y[w.sliceStart[s] + k] : 0.0;
        time += zx * zx + zy * zy;
      }
      double freq = 0.0;
      for (std::size_t b = 0; b < w.bins(); ++b) {
        const double X = w.slice(s)[b] * wsum * 1e-6;  // |X_k| (one-sided: 2|X_k|)
        if (full) freq += X * X;
        else if (b == 0) freq += X * X;  // DC counted once (n odd: no Nyquist bin)
        else freq += 2.0 * (X / 2.0) * (X / 2.0);
      }
      EXPECT_NEAR(freq / (n * time), 1.0, 1e-12) << (full ? "full" : "real") << " slice " << s;
    }
  }
}

TEST(Waterfall, FullSpectrumSeparatesForwardAndBackwardWhirl) {
  // x + i y = A exp(+i w t) whirls from +x to +y (forward): only +f. An ellipse
  // x = a cos, y = b sin is the sum of a forward circle (a+b)/2 and a backward one (a-b)/2
  // (Goldman & Muszynska, "Application of full spectrum to rotating machinery diagnostics",
  // Orbit 20 (1999)).
  const double fs = 10000.0, f = 300.0;
  WaterfallParams p;
  p.fixedWindow = 0.05;  // 20 Hz bins: 300 Hz on bin 15
  const std::vector<double> speed(10000, 700.0);
  auto orbit = [&](double a, double b) {
    std::vector<double> x(speed.size()), y(speed.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      x[k] = a * 1e-6 * std::cos(2 * kPi * f * k / fs);
      y[k] = b * 1e-6 * std::sin(2 * kPi * f * k / fs);
    }
    return computeFullSpectrumWaterfall(x, y, speed, fs, p);
  };
  auto at = [](const Waterfall& w, double freq) {
    for (std::size_t b = 0; b < w.bins(); ++b)
      if (std::abs(w.frequency[b] - freq) < 1e-9) return w.slice(2)[b];
    return -1.0;
  };
  const Waterfall fwd = orbit(3.0, 3.0), bwd = orbit(3.0, -3.0), ell = orbit(4.0, 2.0);
  EXPECT_NEAR(at(fwd, +300.0), 3.0, 1e-9);
  EXPECT_LT(at(fwd, -300.0), 1e-9);
  EXPECT_NEAR(at(bwd, -300.0), 3.0, 1e-9);
  EXPECT_LT(at(bwd, +300.0), 1e-9);
  EXPECT_NEAR(at(ell, +300.0), 3.0, 1e-9);
  EXPECT_NEAR(at(ell, -300.0), 1.0, 1e-9);
  // The frequency axis runs from -fs/2 upwards in steps of 1/T.
  EXPECT_DOUBLE_EQ(fwd.frequency.front(), -5000.0);
  EXPECT_DOUBLE_EQ(fwd.frequency[1] - fwd.frequency[0], 20.0);
}

TEST(Waterfall, SliceSpeedIsTheSpeedAtTheWindowCentre) {
  // The periodic Hann window is symmetric about sample N/2, so its weighted mean of a
  // linear ramp is the ramp at the window centre.
  const double fs = 20000.0;
  const auto f = linearRamp(333.0, 3000.0, 2.0, fs);
  std::vector<double> x(f.size(), 0.0);
  const Waterfall w = computeWaterfall(x, f, fs);
  ASSERT_GT(w.slices(), 10u);
  for (std::size_t s = 0; s < w.slices(); s += 17)
    EXPECT_NEAR(w.sliceSpeed[s], 333.0 + 2667.0 * w.sliceTime[s] / 2.0, 1e-9);
}

}  // namespace
}  // namespace rotorsim

namespace rotorsim {
namespace {

TEST(Waterfall, ConcurrentAnalysesAgreeWithSequentialOnes) {
  // `rotorsim study` may analyse two runs at once: FFTW plans are made under a lock and
  // executed without one; the results must equal the sequential ones bit for bit.
  const double fs = 10000.0;
  const auto f = linearRamp(333.0, 1500.0, 1.0, fs);
  std::vector<double> x(f.size()), y(f.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = 1e-6 * std::cos(0.37 * k);
    y[k] = 1e-6 * std::sin(0.11 * k);
  }
  const Waterfall a = computeWaterfall(x, f, fs);
  const Waterfall b = computeFullSpectrumWaterfall(x, y, f, fs);
  Waterfall a2, b2;
  std::thread t1([&] { a2 = computeWaterfall(x, f, fs); });
  std::thread t2([&] { b2 = computeFullSpectrumWaterfall(x, y, f, fs); });
  t1.join();
  t2.join();
  EXPECT_EQ(a.amplitude, a2.amplitude);
  EXPECT_EQ(b.amplitude, b2.amplitude);
}

TEST(Waterfall, RunUpFromStandstillGetsAFiniteWindow) {
  // f_min is floored at 5 % of the top speed: 0 -> 1000 Hz in 1 s uses f_min = 50 Hz,
  // T_res = 1/(0.1*50) = 0.2 s, T_speed = 0.05*50/1000 = 2.5 ms: the resolution rule wins
  // (flagged), N = 0.2 s * 10 kHz = 2000.
  const double fs = 10000.0;
  const auto f = linearRamp(0.0, 1000.0, 1.0, fs);
  const WaterfallWindow w = chooseWaterfallWindow(f, fs);
  EXPECT_EQ(w.rule, "resolution");
  EXPECT_TRUE(w.speedChangeExceeded);
  EXPECT_NEAR(static_cast<double>(w.length), 2000.0, 1.0);
}

}  // namespace
}  // namespace rotorsim

namespace rotorsim {
namespace {

TEST(Waterfall, NaNTailOfAFailedRunStaysLocal) {
  // Samples after a failure are NaN: slices before it are unchanged, the others finite.
  const double fs = 10000.0;
  const auto f = linearRamp(333.0, 900.0, 1.0, fs);
  std::vector<double> x(f.size());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = 1e-6 * std::cos(0.3 * k);
  const Waterfall clean = computeWaterfall(x, f, fs);
  for (std::size_t k = 8000; k < x.size(); ++k) x[k] = std::nan("");
  const Waterfall failed = computeWaterfall(x, f, fs);
  for (std::size_t s = 0; s < failed.slices(); ++s) {
    const bool before = failed.sliceStart[s] + failed.window.length <= 8000;
    for (std::size_t b = 0; b < failed.bins(); ++b) {
      ASSERT_TRUE(std::isfinite(failed.slice(s)[b]));
      if (before) {
        ASSERT_EQ(failed.slice(s)[b], clean.slice(s)[b]);
      }
    }
  }
}

}  // namespace
}  // namespace rotorsim
