#include "core/post/WindowOutputs.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/post/FftPlan.h"
#include "core/post/RunUpChannels.h"
#include "core/post/SpectralPeak.h"

namespace rotorsim {

namespace {

int dofIndex(const RunLayout& l, const std::string& name) {
  const auto it = std::find(l.dofNames.begin(), l.dofNames.end(), name);
  if (it == l.dofNames.end()) throw std::invalid_argument("window outputs: no dof " + name);
  return static_cast<int>(it - l.dofNames.begin());
}

// Hann-windowed amplitude spectrum, scaled so that a tone of amplitude A reads A at its bin.
std::vector<double> hannAmplitude(const std::vector<double>& x) {
  const std::size_t n = x.size();
  RealFftPlan plan(n);
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * double(k) / double(n));
    plan.input()[k] = w * x[k];
    sum += w;
  }
  plan.execute();
  std::vector<double> a(n / 2 + 1);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = 2.0 * std::abs(plan.output()[k]) / sum;
  return a;
}

}  // namespace

std::vector<WindowOutput> windowOutputs(const RunLayout& layout, const std::vector<RunSample>& w) {
  const std::size_t n = w.size();
  if (n < 16) throw std::invalid_argument(fmt::format("window outputs: {} samples, need at least 16", n));
  const std::vector<AnalysisSensor> sensors = sensorsFromLayout(layout);
  const AnalysisSensor* sensor = nullptr;
  const std::string disk = diskPlaneOf(sensors);
  for (const AnalysisSensor& s : sensors)
    if (s.name == disk) sensor = &s;
  if (!sensor) throw std::invalid_argument("window outputs: the run has no sensor plane");

  std::vector<WindowOutput> out;
  double rotor = 0.0;
  for (const RunSample& s : w) rotor += s.rotorSpeed;
  rotor /= double(n);

  // Displacements about their window mean.
  const int ix = dofIndex(layout, sensor->xDof), iy = dofIndex(layout, sensor->yDof);
  std::vector<double> dev[2];
  double orbitSquare = 0.0;  // (x_rms^2 + y_rms^2) / 2 [m^2]
  for (int c = 0; c < 2; ++c) {
    const int i = c == 0 ? ix : iy;
    double mean = 0.0;
    for (const RunSample& s : w) mean += s.dof[i];
    mean /= double(n);
    double sq = 0.0, peak = 0.0;
    dev[c].resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      dev[c][k] = w[k].dof[i] - mean;
      sq += dev[c][k] * dev[c][k];
      peak = std::max(peak, std::abs(dev[c][k]));
    }
    orbitSquare += 0.5 * sq / double(n);
    const char* axis = c == 0 ? "x" : "y";
    out.push_back({fmt::format("{}.{}_rms", sensor->name, axis), "um", std::sqrt(sq / double(n)) * 1e6});
    out.push_back({fmt::format("{}.{}_peak", sensor->name, axis), "um", peak * 1e6});
  }

  // The sub-synchronous peak of both axes together.
  const std::vector<double> ax = hannAmplitude(dev[0]), ay = hannAmplitude(dev[1]);
  std::vector<double> a(ax.size());
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = std::sqrt(0.5 * (ax[k] * ax[k] + ay[k] * ay[k]));
  const double df = layout.sampleRate / double(n);
  const std::size_t first = std::max<std::size_t>(3, std::size_t(std::ceil(0.1 * rotor / df)));
  const std::size_t last = std::min(a.size() - 2, std::size_t(std::floor(0.8 * rotor / df)));
  SpectralPeak peak;
  if (last > first) peak = hannPeak(a.data(), a.size(), 0.0, df, first, last);
  // A "peak" below 1 % of the orbit's RMS radius is the spectrum's floor, not a whirl: none.
  if (peak.found && !(peak.amplitude >= 0.01 * std::sqrt(orbitSquare))) peak.found = false;
  out.push_back({sensor->name + ".subsync_frequency", "Hz", peak.found ? peak.frequency : 0.0});
  out.push_back({sensor->name + ".subsync_amplitude", "um", peak.found ? peak.amplitude * 1e6 : 0.0});

  for (std::size_t r = 0; r < layout.ringNames.size(); ++r) {
    double ring = 0.0;
    for (const RunSample& s : w) ring += s.ringSpeed[r];
    out.push_back({layout.ringNames[r] + ".ring_speed_ratio", "-", rotor != 0.0 ? ring / double(n) / rotor : 0.0});
  }
  for (std::size_t f = 0; f < layout.filmNames.size(); ++f) {
    double fMin = 1e300, hMin = 1e300, pMax = -1e300, sq = 0.0, fPatch = 1e300, pPatch = -1e300;
    for (const RunSample& s : w) {
      fPatch = std::min(fPatch, s.minPatchFraction[f]);
      pPatch = std::max(pPatch, s.maxPatchPressure[f]);
      fMin = std::min(fMin, s.minFraction[f]);
      hMin = std::min(hMin, s.minGap[f]);
      pMax = std::max(pMax, s.maxPressure[f]);
      sq += s.filmForceX[f] * s.filmForceX[f] + s.filmForceY[f] * s.filmForceY[f];
    }
    const std::string& name = layout.filmNames[f];
    out.push_back({name + ".F_min", "-", fMin});
    out.push_back({name + ".F_min_patch", "-", fPatch});
    out.push_back({name + ".h_min", "um", hMin * 1e6});
    out.push_back({name + ".p_max", "MPa", pMax * 1e-6});
    out.push_back({name + ".p_max_patch", "MPa", pPatch * 1e-6});
    out.push_back({name + ".force_rms", "N", std::sqrt(sq / double(n))});
  }
  return out;
}

}  // namespace rotorsim
