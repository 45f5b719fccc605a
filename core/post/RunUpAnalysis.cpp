#include "core/post/RunUpAnalysis.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/InputError.h"
#include "core/post/Eccentricity.h"

namespace rotorsim {
namespace {

std::vector<double> ringSpeedOf(const RunData& run, int ring) {
  const auto& ts = run.series;
  const std::size_t nr = run.layout.ringNames.size();
  if (nr == 0) return {};
  if (ring >= static_cast<int>(nr))
    throw InputError(fmt::format("analysis: ring #{} requested, the run has {} rings", ring, nr));
  if (ring >= 0) return columnOf(ts.ringSpeed, ts.samples, nr, static_cast<std::size_t>(ring));
  std::vector<double> mean(ts.samples, 0.0);
  for (std::size_t k = 0; k < ts.samples; ++k) {
    for (std::size_t c = 0; c < nr; ++c) mean[k] += ts.ringSpeed[k * nr + c];
    mean[k] /= static_cast<double>(nr);
  }
  return mean;
}

}  // namespace

RunUpAnalysis analyzeRunUp(const RunData& run, const std::vector<AnalysisSensor>& sensors,
                           const std::vector<AnalysisBearing>& bearings, const RunUpAnalysisParams& p) {
  RunUpAnalysis out;
  out.params = p;
  const auto& ts = run.series;
  const double fs = run.layout.sampleRate;
  for (const AnalysisSensor& spec : sensors) {
    SensorAnalysis s;
    s.name = spec.name;
    const auto x = dofColumn(run, spec.xDof);
    const auto y = dofColumn(run, spec.yDof);
    s.waterfall = computeWaterfall(x, ts.rotorSpeed, fs, p.waterfall);
    s.fullSpectrum = computeFullSpectrumWaterfall(x, y, ts.rotorSpeed, fs, p.waterfall);
    const Waterfall& w = p.detectOnFullSpectrum ? s.fullSpectrum : s.waterfall;
    const auto ring = ringSpeedOf(run, spec.ring);
    const auto ringPerSlice = ring.empty() ? std::vector<double>() : sliceAverage(w, ring);
    s.whip = detectOilWhip(w, p.whip, ringPerSlice);
    out.sensors.push_back(std::move(s));
  }
  for (const AnalysisBearing& spec : bearings) {
    BearingAnalysis b;
    b.name = spec.name;
    // Eq. 17 with the operating clearance where the run recorded it (thermal, docs/model.md#oil-and-temperatures).
    const std::size_t nf = run.layout.filmNames.size();
    auto clearance = [&](int film, double nominal) {
      if (film >= 0 && static_cast<std::size_t>(film) < nf && !ts.clearance.empty())
        return columnOf(ts.clearance, ts.samples, nf, static_cast<std::size_t>(film));
      return std::vector<double>{nominal};
    };
    const std::vector<double> ci = clearance(spec.innerFilm, spec.innerClearance);
    const std::vector<double> ca = clearance(spec.outerFilm, spec.outerClearance);
    const auto e = normalisedEccentricity(dofColumn(run, spec.shaftX), dofColumn(run, spec.shaftY),
                                          dofColumn(run, spec.ringX), dofColumn(run, spec.ringY), ci, ca);
    b.shaftEccentricity = binOverSpeed(ts.rotorSpeed, e.shaft, p.speedBinWidth);
    b.ringEccentricity = binOverSpeed(ts.rotorSpeed, e.ring, p.speedBinWidth);
    for (double v : e.shaft) b.maxShaftEccentricity = std::max(b.maxShaftEccentricity, v);
    for (double v : e.ring) b.maxRingEccentricity = std::max(b.maxRingEccentricity, v);
    const auto ring = ringSpeedOf(run, spec.ring);
    if (!ring.empty()) b.ringSpeedRatio = binOverSpeed(ts.rotorSpeed, ratio(ring, ts.rotorSpeed), p.speedBinWidth);
    {
      const auto sx = dofColumn(run, spec.shaftX), sy = dofColumn(run, spec.shaftY);
      const auto rx = dofColumn(run, spec.ringX), ry = dofColumn(run, spec.ringY);
      std::vector<double> jx(sx.size()), jy(sy.size());
      for (std::size_t k = 0; k < sx.size(); ++k) jx[k] = sx[k] - rx[k], jy[k] = sy[k] - ry[k];
      const double fs = run.layout.sampleRate;
      if (p.detectOnFullSpectrum) {
        b.journalInRing = computeFullSpectrumWaterfall(jx, jy, ts.rotorSpeed, fs, p.waterfall);
        b.ringInHousing = computeFullSpectrumWaterfall(rx, ry, ts.rotorSpeed, fs, p.waterfall);
      } else {
        b.journalInRing = computeWaterfall(jx, ts.rotorSpeed, fs, p.waterfall);
        b.ringInHousing = computeWaterfall(rx, ts.rotorSpeed, fs, p.waterfall);
      }
    }
    out.bearings.push_back(std::move(b));
  }
  const std::size_t nf = run.layout.filmNames.size();
  for (std::size_t f = 0; f < nf; ++f) {
    FilmAnalysis a;
    a.name = run.layout.filmNames[f];
    a.minFraction = channelMinimum(columnOf(ts.minFraction, ts.samples, nf, f), ts.time, ts.rotorSpeed);
    a.minGap = channelMinimum(columnOf(ts.minGap, ts.samples, nf, f), ts.time, ts.rotorSpeed);
    if (ts.minPatchFraction.size() == ts.samples * nf && ts.samples > 0)
      a.minPatchFraction = channelMinimum(columnOf(ts.minPatchFraction, ts.samples, nf, f), ts.time, ts.rotorSpeed);
    if (f < run.snapshotTimes.size() && !run.snapshotTimes[f].empty() && a.minFraction.found) {
      const auto& t = run.snapshotTimes[f];
      std::size_t best = 0;
      for (std::size_t k = 1; k < t.size(); ++k)
        if (std::abs(t[k] - a.minFraction.time) < std::abs(t[best] - a.minFraction.time)) best = k;
      a.nearestSnapshot = static_cast<long>(best);
    }
    bool before = false;
    for (std::size_t k = 0; k < ts.samples; ++k) {
      const bool c = ts.contact[k * nf + f] != 0;
      a.contactSamples += c;
      a.contactEvents += c && !before;
      before = c;
    }
    out.films.push_back(std::move(a));
  }
  locateBranches(out);
  return out;
}

void locateBranches(RunUpAnalysis& a) {
  const bool full = a.params.detectOnFullSpectrum;
  for (SensorAnalysis& s : a.sensors) {
    for (WhipRange& r : s.whip.ranges) {
      if (!a.bearings.empty()) {
        double journal = 0.0, ring = 0.0;
        for (const BearingAnalysis& b : a.bearings) {
          journal = std::max(journal, amplitudeAlong(b.journalInRing, r));
          ring = std::max(ring, amplitudeAlong(b.ringInHousing, r));
        }
        r.journalInRingAmplitude = journal;
        r.ringInHousingAmplitude = ring;
        r.strongestIn = journal >= ring ? "journal in ring" : "ring in housing";
        continue;
      }
      double best = -1.0;
      for (const SensorAnalysis& other : a.sensors) {
        const double v = amplitudeAlong(full ? other.fullSpectrum : other.waterfall, r);
        if (v > best) best = v, r.strongestIn = other.name;
      }
    }
  }
}

nlohmann::json analysisJson(const RunUpAnalysis& a) {
  using nlohmann::json;
  json j;
  const auto& wp = a.params.whip;
  j["thresholds"] = {{"band_orders", {wp.bandLowOrder, wp.bandHighOrder}},
                     {"guard_bins", wp.guardBins},
                     {"absolute_um", wp.absoluteThreshold},
                     {"relative_to_median", wp.relativeThreshold},
                     {"merge_gap_Hz", wp.mergeGap},
                     {"frequency_jump_bins", wp.frequencyJumpBins},
                     {"min_slices", wp.minSlices},
                     {"sidelobe_margin", wp.sidelobeMargin},
                     {"spectrum", a.params.detectOnFullSpectrum ? "full (forward)" : "x"}};
  json sensors = json::object();
  for (const auto& s : a.sensors) {
    const auto& win = s.waterfall.window;
    json ranges = json::array(), freqs = json::array(), detail = json::array();
    for (const auto& r : s.whip.ranges) {
      ranges.push_back({r.from, r.to});
      freqs.push_back(r.meanFrequency);
      auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
      json d = {{"from_Hz", r.from},
                {"to_Hz", r.to},
                {"frequency_from_Hz", r.points.front().frequency},
                {"frequency_to_Hz", r.points.back().frequency},
                {"frequency_min_Hz", r.frequencyMin},
                {"frequency_max_Hz", r.frequencyMax},
                {"mean_frequency_Hz", r.meanFrequency},
                {"frequency_at_peak_Hz", r.frequencyAtPeak},
                {"peak_amplitude_um", r.peakAmplitude},
                {"slices", r.points.size()},
                {"whirl_ratio_to_shaft", r.meanRatioToShaft},
                {"whirl_ratio_to_mean_speed", number(r.meanRatioToMeanSpeed)},
                {"whirl_ratio_to_ring", number(r.meanRatioToRing)},
                {"strongest_in", r.strongestIn.empty() ? json(nullptr) : json(r.strongestIn)},
                {"journal_in_ring_amplitude_um", number(r.journalInRingAmplitude)},
                {"ring_in_housing_amplitude_um", number(r.ringInHousingAmplitude)}};
      detail.push_back(d);
    }
    sensors[s.name] = {
        {"whip_ranges_Hz", ranges},
        {"whip_frequencies_Hz", freqs},
        {"whip_branches", detail},
        {"synchronous_resonance_Hz", s.whip.resonance.rotorSpeed},
        {"synchronous_resonance_amplitude_um", s.whip.resonance.amplitude},
        {"synchronous_resonance_at_edge", s.whip.resonance.atEdge},
        {"window", {{"rule", win.rule}, {"length_s", win.duration}, {"bin_width_Hz", win.binWidth},
                    {"hop_s", static_cast<double>(win.hop) / s.waterfall.sampleRate},
                    {"ramp_rate_Hz_per_s", win.rampRate},
                    {"speed_change_per_window_Hz", win.speedChangePerWindow},
                    {"speed_change_exceeded", win.speedChangeExceeded}, {"window", "hann"}}}};
  }
  j["sensors"] = sensors;
  json bearings = json::object();
  for (const auto& b : a.bearings)
    bearings[b.name] = {{"eps_S_max", b.maxShaftEccentricity}, {"eps_FRB_max", b.maxRingEccentricity}};
  j["bearings"] = bearings;
  json films = json::object();
  for (const auto& f : a.films) {
    json o;
    if (f.minFraction.found) {
      o["lubricant_fraction_min"] = f.minFraction.value;
      o["at_speed_Hz"] = f.minFraction.rotorSpeed;
      o["at_time_s"] = f.minFraction.time;
    } else {
      o["lubricant_fraction_min"] = nullptr;
    }
    if (f.minPatchFraction.found) {
      o["lubricant_fraction_min_patch"] = f.minPatchFraction.value;
      o["patch_at_speed_Hz"] = f.minPatchFraction.rotorSpeed;
    }
    o["h_min_m"] = f.minGap.found ? json(f.minGap.value) : json(nullptr);
    o["contact_samples"] = f.contactSamples;
    o["contact_events"] = f.contactEvents;
    o["nearest_snapshot"] = f.nearestSnapshot;
    films[f.name] = o;
  }
  j["films"] = films;
  return j;
}

}  // namespace rotorsim
