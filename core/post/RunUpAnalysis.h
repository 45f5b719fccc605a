#pragma once
// The whole post-processing of one recorded run-up (docs/model.md#what-the-study-reports), from the run
// file's plain data: per sensor a waterfall, its full spectrum and the oil-whip /
// resonance detection; per bearing the Eq. 17 eccentricities and the ring speed ratio over
// speed; per film the minimum lubricant fraction of the run-up, where it occurred and the
// contact count. analysisJson() gives the machine-readable summary (analysis.json).
//
// Detection runs on the real spectrum of the sensor's x signal by default: that is what
// one displacement probe measures, so simulated and measured run-ups go through the same
// code with the same thresholds. detectOnFullSpectrum = true uses the forward half of the
// x + i y spectrum instead.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/record/RunData.h"
#include "core/post/OilWhipDetection.h"
#include "core/post/SpeedBins.h"
#include "core/post/Waterfall.h"

namespace rotorsim {

// A sensor plane and a bearing as the analysis sees them: by the names of their run-file
// channels (distinct from the rotor model's SensorSpec / BearingSpec, core/rotor).
struct AnalysisSensor {
  std::string name;          // e.g. "S2"
  std::string xDof, yDof;    // dof names in the run file [m]
  int ring = -1;             // ring for (Omega + omega_R)/2; -1: mean of all rings
};

struct AnalysisBearing {
  std::string name;                          // e.g. "B1"
  std::string shaftX, shaftY, ringX, ringY;  // dof names [m]
  int ring = 0;                              // index into the run's rings
  double innerClearance = 8.5e-6, outerClearance = 30e-6;  // c_i, c_a [m] (Table 3)
  // Films whose recorded operating clearance (clearance_m, per sample) replaces c_i, c_a;
  // -1, or a run without clearance_m: the constant values above.
  int innerFilm = -1, outerFilm = -1;
};

struct RunUpAnalysisParams {
  WaterfallParams waterfall;
  OilWhipParams whip;
  bool detectOnFullSpectrum = false;
  double speedBinWidth = 10.0;  // [Hz] for eccentricities and ring speed ratio over speed
};

struct SensorAnalysis {
  std::string name;
  Waterfall waterfall;     // of x
  Waterfall fullSpectrum;  // of x + i y
  OilWhipAnalysis whip;
};

struct BearingAnalysis {
  std::string name;
  SpeedBins shaftEccentricity, ringEccentricity;  // eps_S, eps_FRB (max per bin)
  SpeedBins ringSpeedRatio;                       // omega_R / Omega
  // Spectra of the journal relative to the ring (x_S - x_R) and of the ring in the housing
  // (x_R), on the spectrum the detection uses: they tell in which film a branch lives.
  Waterfall journalInRing, ringInHousing;
  double maxShaftEccentricity = 0.0, maxRingEccentricity = 0.0;
};

struct FilmAnalysis {
  std::string name;
  ChannelExtremum minFraction;   // F_min over the run-up with time and speed
  // The same of the fraction's mean over fixed patches (core/film/FilmPatches.h); not found
  // in runs recorded before the channel existed (format < 4).
  ChannelExtremum minPatchFraction;
  ChannelExtremum minGap;        // h_min over the run-up [m]
  long nearestSnapshot = -1;     // field snapshot closest in time to minFraction (-1: none)
  std::size_t contactSamples = 0, contactEvents = 0;  // samples in contact, onsets
};

struct RunUpAnalysis {
  RunUpAnalysisParams params;
  std::vector<SensorAnalysis> sensors;
  std::vector<BearingAnalysis> bearings;
  std::vector<FilmAnalysis> films;
};

// Where each branch is strongest: with bearings, "journal in ring" when the largest amplitude
// along the branch in the journal-relative-to-ring spectra (over all bearings) is at least
// that in the ring-in-housing spectra, else "ring in housing" (both amplitudes kept, in um:
// the displacement in each film); without bearings, the sensor with the largest amplitude
// along the branch.
void locateBranches(RunUpAnalysis& analysis);

// Unknown dof names are InputErrors listing the run's dofs. Branches are located
// (locateBranches) before returning.
RunUpAnalysis analyzeRunUp(const RunData& run, const std::vector<AnalysisSensor>& sensors,
                           const std::vector<AnalysisBearing>& bearings,
                           const RunUpAnalysisParams& params = {});

// Summary: window and thresholds used, per sensor whip_ranges_Hz [[from, to], ...],
// whip_frequencies_Hz (mean per range), whip_branches (every branch: speed and frequency
// range, whirl ratios, where it is strongest), synchronous_resonance_Hz; per
// bearing maximum eccentricities; per film lubricant_fraction_min with at_speed_Hz,
// at_time_s, contact counts.
nlohmann::json analysisJson(const RunUpAnalysis& analysis);

}  // namespace rotorsim
