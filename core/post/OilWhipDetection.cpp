#include "core/post/OilWhipDetection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/post/SpectralPeak.h"

namespace rotorsim {
namespace {

// Median of a slice's amplitudes (over the positive half for a full spectrum); `scratch`
// is reused between slices.
double medianOf(const double* a, std::size_t n, std::vector<double>& scratch) {
  scratch.assign(a, a + n);
  auto mid = scratch.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(scratch.begin(), mid, scratch.end());
  return *mid;
}

// Index range [first, last] of bins with frequency in [lo, hi] (inclusive), clipped.
bool binRange(const Waterfall& w, double lo, double hi, std::size_t& first, std::size_t& last) {
  const auto& f = w.frequency;
  const auto b = std::lower_bound(f.begin(), f.end(), lo);
  const auto e = std::upper_bound(f.begin(), f.end(), hi);
  if (b >= e) return false;
  first = static_cast<std::size_t>(b - f.begin());
  last = static_cast<std::size_t>(e - f.begin()) - 1;
  return true;
}

}  // namespace

OilWhipAnalysis detectOilWhip(const Waterfall& w, const OilWhipParams& p,
                              std::span<const double> ring) {
  const std::size_t ns = w.slices(), nb = w.bins();
  if (!ring.empty() && ring.size() != ns)
    throw std::invalid_argument("detectOilWhip: ring speed needs one value per slice");
  OilWhipAnalysis r;
  r.params = p;
  r.subSynchronousAmplitude.assign(ns, 0.0);
  r.subSynchronousFrequency.assign(ns, 0.0);
  r.noiseFloor.assign(ns, 0.0);
  r.synchronousAmplitude.assign(ns, 0.0);
  r.active.assign(ns, 0);
  const double df = w.window.binWidth;
  const double f0 = w.frequency.empty() ? 0.0 : w.frequency.front();
  // The noise floor is taken over the non-negative frequencies (all bins of a real signal).
  std::size_t posFirst = 0;
  while (posFirst < nb && w.frequency[posFirst] < 0.0) ++posFirst;
  std::vector<double> scratch;
  scratch.reserve(nb);
  std::vector<WhirlPoint> points(ns);

  for (std::size_t s = 0; s < ns; ++s) {
    const double* a = w.slice(s);
    const double f = w.sliceSpeed[s];
    r.noiseFloor[s] = medianOf(a + posFirst, nb - posFirst, scratch);
    // 1X.
    std::size_t first = 0, last = 0;
    if (binRange(w, f - p.synchronousSearchBins * df, f + p.synchronousSearchBins * df, first, last))
      r.synchronousAmplitude[s] = hannPeak(a, nb, f0, df, first, last).amplitude;
    // Sub-synchronous band.
    const double lo = std::max(p.bandLowOrder * f, p.guardBins * df);
    const double hi = std::min(p.bandHighOrder * f, f - p.guardBins * df);
    if (lo >= hi || !binRange(w, lo, hi, first, last)) continue;
    const SpectralPeak pk = hannPeak(a, nb, f0, df, first, last);
    r.subSynchronousAmplitude[s] = pk.amplitude;
    r.subSynchronousFrequency[s] = pk.frequency;
    // Threshold on the bin value itself (the interpolated amplitude is only for reporting).
    const double level = a[pk.bin];
    r.active[s] = level >= p.absoluteThreshold && level >= p.relativeThreshold * r.noiseFloor[s];
    WhirlPoint& pt = points[s];
    pt.rotorSpeed = f;
    pt.time = w.sliceTime[s];
    pt.frequency = pk.frequency;
    pt.amplitude = pk.amplitude;
    pt.ratioToShaft = pk.frequency / f;
    pt.ratioToMeanSpeed = ring.empty() ? std::numeric_limits<double>::quiet_NaN()
                                       : pk.frequency / (0.5 * (f + ring[s]));
  }

  // Active slices -> runs. A run continues across gaps up to mergeGap of rotor speed and
  // while the sub-synchronous frequency moves by at most frequencyJump bins from one active
  // slice to the next; a larger jump is the next mode locking in (a new branch).
  const double jump = p.frequencyJumpBins * df;
  struct Run {
    std::size_t first, last;
    std::vector<std::size_t> slices;
  };
  std::vector<Run> runs;
  for (std::size_t s = 0; s < ns; ++s) {
    if (!r.active[s]) continue;
    if (!runs.empty()) {
      Run& b = runs.back();
      const bool close = std::abs(w.sliceSpeed[s] - w.sliceSpeed[b.last]) <= p.mergeGap;
      const bool same = std::abs(points[s].frequency - points[b.last].frequency) <= jump;
      if (close && same) {
        b.last = s;
        b.slices.push_back(s);
        continue;
      }
    }
    runs.push_back({s, s, {s}});
  }
  // Runs shorter than minSlices are flicker; drop them, then rejoin neighbours that a
  // dropped flicker had split (close in speed and in frequency).
  std::vector<Run> kept;
  for (Run& run : runs) {
    if (static_cast<int>(run.slices.size()) < p.minSlices) continue;
    if (!kept.empty()) {
      Run& b = kept.back();
      if (std::abs(w.sliceSpeed[run.first] - w.sliceSpeed[b.last]) <= p.mergeGap &&
          std::abs(points[run.first].frequency - points[b.last].frequency) <= jump) {
        b.last = run.last;
        b.slices.insert(b.slices.end(), run.slices.begin(), run.slices.end());
        continue;
      }
    }
    kept.push_back(std::move(run));
  }
  for (const Run& run : kept) {
    WhipRange range;
    for (std::size_t s : run.slices) range.points.push_back(points[s]);
    range.from = w.sliceSpeed[run.first];
    range.to = w.sliceSpeed[run.last];
    double sumF = 0.0, sumR = 0.0;
    for (const auto& pt : range.points) {
      sumF += pt.frequency;
      sumR += pt.ratioToShaft;
      if (pt.amplitude > range.peakAmplitude) {
        range.peakAmplitude = pt.amplitude;
        range.frequencyAtPeak = pt.frequency;
      }
    }
    range.meanFrequency = sumF / static_cast<double>(range.points.size());
    range.meanRatioToShaft = sumR / static_cast<double>(range.points.size());
    r.ranges.push_back(std::move(range));
  }

  // Synchronous resonance: the largest 1X amplitude, parabola through its neighbours.
  if (ns > 0) {
    const auto it = std::max_element(r.synchronousAmplitude.begin(), r.synchronousAmplitude.end());
    const std::size_t k = static_cast<std::size_t>(it - r.synchronousAmplitude.begin());
    auto& res = r.resonance;
    res.rotorSpeed = w.sliceSpeed[k];
    res.amplitude = *it;
    res.time = w.sliceTime[k];
    res.atEdge = k == 0 || k + 1 == ns;
    if (!res.atEdge) {
      const double ym = r.synchronousAmplitude[k - 1], y0 = *it, yp = r.synchronousAmplitude[k + 1];
      const double denom = ym - 2.0 * y0 + yp;
      if (denom < 0.0) {
        const double d = std::clamp(0.5 * (ym - yp) / denom, -0.5, 0.5);
        const double step = d >= 0 ? w.sliceSpeed[k + 1] - w.sliceSpeed[k] : w.sliceSpeed[k] - w.sliceSpeed[k - 1];
        const double tstep = d >= 0 ? w.sliceTime[k + 1] - w.sliceTime[k] : w.sliceTime[k] - w.sliceTime[k - 1];
        res.rotorSpeed += d * step;
        res.time += d * tstep;
        res.amplitude = y0 - 0.25 * (ym - yp) * d;
      }
    }
  }
  return r;
}

}  // namespace rotorsim
