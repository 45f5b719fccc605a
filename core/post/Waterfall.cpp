#include "core/post/Waterfall.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/InputError.h"
#include "core/post/FftPlan.h"

namespace rotorsim {
namespace {

// Least-squares slope of the rotor speed over sample index, times fs: |df/dt| [Hz/s].
double rampRate(std::span<const double> f, double fs) {
  const std::size_t n = f.size();
  if (n < 2) return 0.0;
  const double mid = 0.5 * static_cast<double>(n - 1);
  double sxy = 0.0, sxx = 0.0, mean = 0.0;
  for (double v : f) mean += v;
  mean /= static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = static_cast<double>(k) - mid;
    sxy += dx * (f[k] - mean);
    sxx += dx * dx;
  }
  return std::abs(sxy / sxx) * fs;
}

// A failed run may end in NaN samples; they must not turn whole slices into NaN.
double finiteOrZero(double v) { return std::isfinite(v) ? v : 0.0; }

std::vector<double> hannWindow(std::size_t n) {
  // Periodic Hann (DFT-even): sums to exactly n/2, constant overlap-add at hop n/4.
  std::vector<double> w(n);
  for (std::size_t k = 0; k < n; ++k)
    w[k] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n));
  return w;
}

void layOutSlices(Waterfall& wf, std::span<const double> speed, const std::vector<double>& w) {
  const std::size_t n = wf.window.length, hop = wf.window.hop;
  double wsum = 0.0;
  for (double v : w) wsum += v;
  for (std::size_t s0 = 0; s0 + n <= speed.size(); s0 += hop) {
    double fw = 0.0;
    for (std::size_t k = 0; k < n; ++k) fw += w[k] * speed[s0 + k];
    wf.sliceStart.push_back(s0);
    wf.sliceTime.push_back((static_cast<double>(s0) + 0.5 * static_cast<double>(n)) / wf.sampleRate);
    wf.sliceSpeed.push_back(fw / wsum);
  }
}

}  // namespace

WaterfallWindow chooseWaterfallWindow(std::span<const double> speed, double fs,
                                      const WaterfallParams& p) {
  if (!(fs > 0.0)) throw std::invalid_argument("waterfall: sample rate must be > 0");
  if (speed.empty()) throw std::invalid_argument("waterfall: empty signal");
  WaterfallWindow w;
  w.rampRate = rampRate(speed, fs);
  double T = 0.0;
  if (p.fixedWindow > 0.0) {
    T = p.fixedWindow;
    w.rule = "fixed";
  } else {
    // f_min at least 5 % of the top speed: a run-up from standstill still gets a finite window.
    const auto [lo, hi] = std::minmax_element(speed.begin(), speed.end());
    const double fmin = std::max(*lo, 0.05 * *hi);
    if (!(fmin > 0.0))
      throw InputError("waterfall: the rotor speed never rises above 0 Hz; the window rule needs a "
                       "turning rotor (or set a fixed window)");
    const double tRes = 1.0 / (p.resolutionOrder * fmin);
    if (w.rampRate <= 0.0) {
      T = tRes;
      w.rule = "resolution";
    } else {
      const double tChirp = 1.0 / std::sqrt(w.rampRate);
      const double tSpeed = p.maxSpeedChange * fmin / w.rampRate;
      if (tRes > tSpeed) {
        T = tRes;
        w.rule = "resolution";
        w.speedChangeExceeded = true;
      } else if (tChirp < tRes) {
        T = tRes;
        w.rule = "resolution";
      } else if (tChirp > tSpeed) {
        T = tSpeed;
        w.rule = "speed";
      } else {
        T = tChirp;
        w.rule = "chirp";
      }
    }
  }
  w.length = static_cast<std::size_t>(std::floor(T * fs));
  if (w.length < 8) w.length = 8;
  if (w.length > speed.size())
    throw InputError(fmt::format("waterfall: the record holds {:.4g} s of samples, one analysis "
                                 "window ({} rule) needs {:.4g} s: run longer or set a fixed window",
                                 static_cast<double>(speed.size()) / fs, w.rule,
                                 static_cast<double>(w.length) / fs));
  w.hop = std::max<std::size_t>(1, static_cast<std::size_t>(
                                       std::lround(static_cast<double>(w.length) * (1.0 - p.overlap))));
  w.duration = static_cast<double>(w.length) / fs;
  w.binWidth = 1.0 / w.duration;
  w.speedChangePerWindow = w.rampRate * w.duration;
  w.coherentGain = 0.5;
  return w;
}

Waterfall computeWaterfall(std::span<const double> x, std::span<const double> speed, double fs,
                           const WaterfallParams& p) {
  if (x.size() != speed.size()) throw std::invalid_argument("waterfall: signal and speed differ in length");
  Waterfall wf;
  wf.sampleRate = fs;
  wf.window = chooseWaterfallWindow(speed, fs, p);
  const std::size_t n = wf.window.length, nb = n / 2 + 1;
  const auto w = hannWindow(n);
  double wsum = 0.0;
  for (double v : w) wsum += v;
  wf.window.coherentGain = wsum / static_cast<double>(n);
  for (std::size_t k = 0; k < nb; ++k) wf.frequency.push_back(static_cast<double>(k) * fs / static_cast<double>(n));
  layOutSlices(wf, speed, w);
  wf.amplitude.assign(wf.slices() * nb, 0.0);
  RealFftPlan plan(n);
  double* in = plan.input();
  const std::complex<double>* out = plan.output();
  const double scale = 2.0 * 1e6 / wsum;  // one-sided amplitude, m -> um
  for (std::size_t s = 0; s < wf.slices(); ++s) {
    const std::size_t s0 = wf.sliceStart[s];
    for (std::size_t k = 0; k < n; ++k) in[k] = w[k] * finiteOrZero(x[s0 + k]);
    plan.execute();
    double* a = wf.amplitude.data() + s * nb;
    for (std::size_t k = 0; k < nb; ++k) a[k] = std::abs(out[k]) * scale;
    a[0] *= 0.5;                       // DC has no mirror image
    if (n % 2 == 0) a[nb - 1] *= 0.5;  // nor has Nyquist
  }
  return wf;
}

Waterfall computeFullSpectrumWaterfall(std::span<const double> x, std::span<const double> y,
                                       std::span<const double> speed, double fs,
                                       const WaterfallParams& p) {
  if (x.size() != speed.size() || y.size() != speed.size())
    throw std::invalid_argument("full spectrum: x, y and speed differ in length");
  Waterfall wf;
  wf.sampleRate = fs;
  wf.fullSpectrum = true;
  wf.window = chooseWaterfallWindow(speed, fs, p);
  const std::size_t n = wf.window.length;
  const auto w = hannWindow(n);
  double wsum = 0.0;
  for (double v : w) wsum += v;
  wf.window.coherentGain = wsum / static_cast<double>(n);
  // Bins in ascending frequency: FFT index k maps to (k - n/2 ... ) via a shift by h = n/2
  // (for odd n the highest positive bin is (n-1)/2, the lowest negative -(n-1)/2).
  const std::size_t neg = n / 2;  // number of negative-frequency bins
  for (std::size_t j = 0; j < n; ++j)
    wf.frequency.push_back((static_cast<double>(j) - static_cast<double>(neg)) * fs / static_cast<double>(n));
  layOutSlices(wf, speed, w);
  wf.amplitude.assign(wf.slices() * n, 0.0);
  ComplexFftPlan plan(n);
  std::complex<double>* in = plan.input();
  const std::complex<double>* out = plan.output();
  const double scale = 1e6 / wsum;
  for (std::size_t s = 0; s < wf.slices(); ++s) {
    const std::size_t s0 = wf.sliceStart[s];
    for (std::size_t k = 0; k < n; ++k)
      in[k] = {w[k] * finiteOrZero(x[s0 + k]), w[k] * finiteOrZero(y[s0 + k])};
    plan.execute();
    double* a = wf.amplitude.data() + s * n;
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = (j + n - neg) % n;  // ascending frequency j <- FFT index k
      a[j] = std::abs(out[k]) * scale;
    }
  }
  return wf;
}

std::vector<double> sliceAverage(const Waterfall& wf, std::span<const double> signal) {
  const std::size_t n = wf.window.length;
  const auto w = hannWindow(n);
  double wsum = 0.0;
  for (double v : w) wsum += v;
  std::vector<double> out(wf.slices(), 0.0);
  for (std::size_t s = 0; s < wf.slices(); ++s) {
    const std::size_t s0 = wf.sliceStart[s];
    if (s0 + n > signal.size()) throw std::invalid_argument("sliceAverage: signal too short");
    double acc = 0.0;
    for (std::size_t k = 0; k < n; ++k) acc += w[k] * signal[s0 + k];
    out[s] = acc / wsum;
  }
  return out;
}

}  // namespace rotorsim
