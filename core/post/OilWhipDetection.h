#pragma once
// Automatic detection of the sub-synchronous branches (oil whirl / oil whip) and of the
// synchronous resonance in a run-up waterfall (MODEL.md §6, paper Table 5). The same
// parameters serve every model and measurement data; defaults and their reasons:
//
//   band [0.1, 0.8] x rotor speed: where a floating-ring rotor's fluid-induced whirl lives
//     (outer-film whirl near omega_R/2 ~ 0.1-0.2 X, inner-film whirl near (Omega+omega_R)/2
//     ~ 0.5-0.65 X, whip locked to a natural frequency in between); 0.8 X keeps away from 1X.
//   guard bins 3: the search also stays 3 bins above DC and 3 bins below 1X, outside the
//     +-2-bin Hann main lobes of the static offset and of the unbalance response.
//   absoluteThreshold 0.5 um: half the disk's unbalance eccentricity u_D/m = 0.1 g mm /
//     101 g = 1 um (Table 1); a sub-synchronous component smaller than that is not a branch
//     of the size the paper discusses (its whips reach several um).
//   relativeThreshold 10 (20 dB) over the slice's median amplitude (its noise floor): the
//     measurement's criterion; a simulation's floor is far lower, so there the absolute
//     threshold decides.
//   mergeGap 50 Hz of rotor speed: gaps shorter than that (under 2 % of the 333-3000 Hz
//     run-up; the paper quotes ranges to ~5-10 Hz) split no branch.
//   frequencyJump 3 bins: between consecutive active slices a branch's frequency moves
//     smoothly (a whip locked to a natural frequency, or a whirl at a fixed ratio moves by
//     ratio x one hop's speed change, ~2 Hz here); a jump of more than 3 bins (beyond a Hann
//     main lobe's half-width of 2) is the next mode taking over: a new branch, even with no
//     gap (the paper's 3rd oil whip follows the 2nd at the bearing plane, Fig. 11).
//   minSlices 4: with 75 % overlap, four slices span one window length; a component seen in
//     fewer slices lasted less than a window and is no sustained branch.
// A slice is active when its largest in-band peak passes both thresholds. Active slices
// closer than mergeGap (and without a frequency jump) form a range; ranges with fewer than
// minSlices active slices drop, and neighbours they had split rejoin. The
// range limits are the speeds of the first and last active slice (resolution: one window's
// speed change plus one hop).
// Synchronous resonance: the rotor speed where the 1X amplitude (peak within +-2 bins of
// the slice's rotor speed, Grandke-interpolated) is largest, refined by a parabola through
// the neighbouring slices.
#include <span>
#include <vector>

#include "core/post/Waterfall.h"

namespace rotorsim {

struct OilWhipParams {
  double bandLowOrder = 0.1;
  double bandHighOrder = 0.8;
  double guardBins = 3.0;
  double absoluteThreshold = 0.5;  // [um]
  double relativeThreshold = 10.0; // x median amplitude of the slice
  double mergeGap = 50.0;          // [Hz] rotor speed
  double frequencyJumpBins = 3.0;
  int minSlices = 4;
  double synchronousSearchBins = 2.0;
};

struct WhirlPoint {
  double rotorSpeed = 0.0;   // [Hz]
  double time = 0.0;         // [s]
  double frequency = 0.0;    // [Hz]
  double amplitude = 0.0;    // [um]
  double ratioToShaft = 0.0; // frequency / rotor speed
  double ratioToMeanSpeed = 0.0;  // frequency / ((Omega + omega_R)/2/(2 pi)); NaN without ring speed
};

struct WhipRange {
  double from = 0.0, to = 0.0;       // rotor speed [Hz]
  double peakAmplitude = 0.0;        // [um]
  double frequencyAtPeak = 0.0;      // [Hz]
  double meanFrequency = 0.0;        // [Hz]
  double meanRatioToShaft = 0.0;
  std::vector<WhirlPoint> points;    // active slices in the range
};

struct SynchronousResonance {
  double rotorSpeed = 0.0;  // [Hz]
  double amplitude = 0.0;   // [um]
  double time = 0.0;        // [s]
  bool atEdge = false;      // the maximum sits at the first or last slice: no resonance inside
};

struct OilWhipAnalysis {
  OilWhipParams params;
  std::vector<WhipRange> ranges;
  SynchronousResonance resonance;
  // Per slice (length = waterfall slices): in-band peak, its frequency, noise floor, 1X.
  std::vector<double> subSynchronousAmplitude, subSynchronousFrequency, noiseFloor;
  std::vector<double> synchronousAmplitude;
  std::vector<unsigned char> active;
};

// ringSpeedPerSlice (optional, [Hz], e.g. sliceAverage of the ring speed) gives the whirl
// ratio to (Omega + omega_R)/2. On a full-spectrum waterfall only forward whirl (positive
// frequencies) is searched.
OilWhipAnalysis detectOilWhip(const Waterfall& waterfall, const OilWhipParams& params = {},
                              std::span<const double> ringSpeedPerSlice = {});

}  // namespace rotorsim
