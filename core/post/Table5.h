#pragma once
// The paper's Table 5 ("Summary of rotor response behaviour evaluated at center disk",
// seed paper Sect. 3) with this project's two columns beside it (docs/model.md#what-the-study-reports):
// the measurement and the paper's Half-Sommerfeld and two-phase simulations as typed-in
// reference data (each value with the section it comes from), then the Half-Sommerfeld and
// two-phase columns from two RunUpAnalysis results, plus the third oil whip at the bearing
// plane and the minimum lubricant fraction (paper Sect. 3, Figs. 11-13).
//
// Which detected branch is which row (the same rule for both models; every detected
// branch is listed as well, with its frequency, whirl ratio and where it is strongest, so
// nothing is hidden by the rule). The candidates are the journal's whip branches, those
// strongest in the journal-in-ring spectrum (the paper, Sect. 3: the whirl "is generated via
// the inner lubricating film"); a second component such as the rings whirling in their
// outer films (~0.5 omega_R) is listed but is no row. A sensor none of whose branches is
// labelled "journal in ring" (no bearing channels, or every branch rides on the ring) offers
// all its branches.
//   1st oil whip  the widest candidate at the disk sensor starting below the synchronous resonance
//   2nd oil whip  the widest candidate at the disk sensor starting at or above it
//   3rd oil whip  at the bearing-plane sensor: the candidate starting latest, if it starts
//                 after the 2nd oil whip at the disk began and after the plane's own view
//                 of the 2nd whip (its candidate starting nearest the disk's 2nd); the
//                 paper: "from f ~ 2500 Hz"
//   F_min         per film kind (inner: journal in ring, outer: ring in housing), the lowest
//                 over the bearings, with the rotor speed where it occurred
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/post/RunUpAnalysis.h"

namespace rotorsim {

struct SpeedRange {
  double from = NAN, to = NAN;  // [Hz] rotor speed; NaN = not found / not reported
  bool openEnd = false;         // "from f ~ ..." (the paper gives no end)
  // Detected branches only: mean frequency [Hz], mean whirl ratio to the shaft, where strongest.
  double frequency = NAN, ratioToShaft = NAN;
  std::string strongestIn;
  bool found() const { return std::isfinite(from); }
};

struct Table5Column {
  std::string name;     // column heading
  std::string source;   // where the values come from
  SpeedRange whip1, whip2, whip3;
  double resonance = NAN;                      // [Hz]
  bool resonanceAtEdge = false;                // the 1X maximum sits at the record's edge
  double fMinInner = NAN, fMinOuter = NAN;     // [-]
  double fMinInnerSpeed = NAN, fMinOuterSpeed = NAN;  // [Hz]
  // F_min of the patch means (core/film/FilmPatches.h), where the run recorded them.
  double fMinPatchInner = NAN, fMinPatchOuter = NAN;  // [-]
  std::vector<SpeedRange> diskBranches, bearingBranches;  // every detected range (ours only)
  std::string note;     // e.g. what was not measured
};

struct Table5 {
  std::string diskSensor = "S2", bearingSensor = "B1";
  std::vector<Table5Column> columns;  // measurement, HS (paper), 2-phase (paper), HS (ours), 2-phase (ours)
  std::string detection;              // window and thresholds used for our columns
};

// The rows' rule above on detected branches (each list sorted by start): the three oil whips
// from the disk sensor's branches, its synchronous resonance [Hz] and the bearing-plane
// sensor's branches. `rotorsim study`'s Table 5 and `rotorsim sweep`'s tables use it.
struct OilWhips {
  SpeedRange first, second, third;
};
OilWhips oilWhips(const std::vector<SpeedRange>& diskBranches, double resonanceHz,
                  const std::vector<SpeedRange>& bearingBranches);

// The paper's three columns (reference data).
std::vector<Table5Column> paperTable5Columns();

// One of our columns from an analysis; sensors missing from it are InputErrors naming them.
Table5Column table5Column(const RunUpAnalysis& analysis, const std::string& name, const std::string& source,
                          const std::string& diskSensor = "S2", const std::string& bearingSensor = "B1");

// Paper columns + Half-Sommerfeld + two-phase from the two analyses.
Table5 buildTable5(const RunUpAnalysis& halfSommerfeld, const std::string& halfSommerfeldSource,
                   const RunUpAnalysis& twoPhase, const std::string& twoPhaseSource,
                   const std::string& diskSensor = "S2", const std::string& bearingSensor = "B1");

std::string table5Markdown(const Table5& table);
nlohmann::json table5Json(const Table5& table);

}  // namespace rotorsim
