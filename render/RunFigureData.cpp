#include "render/RunFigureData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/InputError.h"
#include "core/post/Waterfall.h"

namespace rotorsim {

LinePlotData ringSpeedFromRun(const RunData& run, const std::string& path) {
  const RunTimeseries& t = run.series;
  const std::size_t rings = run.layout.ringNames.size();
  if (rings == 0 || t.samples == 0) throw InputError(path + ": no ring speeds recorded");
  LinePlotData d;
  d.title = "Ring speed";
  d.xLabel = "Rotor speed f [Hz]";
  d.yLabel = "Ring speed / rotor speed [\u2212]";
  for (std::size_t r = 0; r < rings; ++r) {
    Series s{run.layout.ringNames[r], r == 0 ? run.meta.model : "", {}, {}};
    const std::vector<double> ring = columnOf(t.ringSpeed, t.samples, rings, r);
    for (std::size_t k = 0; k < t.samples; ++k)
      if (std::abs(t.rotorSpeed[k]) > 1e-9) {
        s.x.push_back(t.rotorSpeed[k]);
        s.y.push_back(ring[k] / t.rotorSpeed[k]);
      }
    d.series.push_back(std::move(s));
  }
  return d;
}

SpectrumMap spectrumFromRun(const RunData& run, const std::string& path, const std::string& dofName) {
  if (run.layout.dofNames.empty() || run.series.samples == 0)
    throw InputError(path + ": no degrees of freedom recorded");
  const std::string name = dofName.empty() ? run.layout.dofNames.front() : dofName;
  const std::vector<double> signal = dofColumn(run, name);  // InputError listing the names
  Waterfall w;
  try {
    w = computeWaterfall(signal, run.series.rotorSpeed, run.layout.sampleRate);
  } catch (const std::invalid_argument& e) {
    throw InputError(path + ": " + e.what());
  }
  SpectrumMap m;
  m.speed = w.sliceSpeed;
  m.frequency = w.frequency;
  m.amplitude = w.amplitude;
  m.amplitudeLabel = "Amplitude of " + name + " [\u00b5m]";
  const double top = *std::max_element(m.speed.begin(), m.speed.end());
  m.frequencyMax = std::min(m.frequency.back(), 1.25 * top);
  return m;
}

int filmIndexInRun(const RunData& run, const std::string& path, const std::string& name) {
  const auto& names = run.layout.filmNames;
  if (names.empty()) throw InputError(path + ": the run has no films");
  if (name.empty()) return 0;
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return int(k);
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  throw InputError("--film = " + name + ": not in " + path + " (films: " + all + ")");
}

FilmExample filmFromSnapshot(const RunData& run, const std::string& path, int film, const FieldSnapshot& snap,
                             double length) {
  const std::size_t n = std::size_t(snap.cellsCircumferential) * snap.cellsAxial;
  if (snap.cellsCircumferential < 2 || snap.cellsAxial < 1 || snap.pressure.size() != n || snap.fraction.size() != n)
    throw InputError(path + ": field snapshot of film " + std::to_string(film) + " does not match its grid");
  FilmExample ex;
  char time[48];
  std::snprintf(time, sizeof time, "%.6g", snap.time);
  ex.spec.name = run.layout.filmNames.at(film) + ", t = " + time + " s";
  ex.spec.length = length;
  ex.spec.radius = length;
  ex.spec.cellsCircumferential = snap.cellsCircumferential;
  ex.spec.cellsAxial = snap.cellsAxial;
  if (!parseCavitationModel(run.meta.model, ex.spec.model)) ex.spec.model = CavitationModel::TwoPhase;
  ex.result.cellsCircumferential = snap.cellsCircumferential;
  ex.result.cellsAxial = snap.cellsAxial;
  ex.result.pressure = snap.pressure;
  ex.result.fraction = snap.fraction;
  return ex;
}

}  // namespace rotorsim
