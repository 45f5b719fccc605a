#pragma once
// The result of one film solve. Plain data, sized once at solver set-up; fields are stored
// for the whole film (both halves, even when the solver used mid-plane symmetry), cell
// (i, j) at index i * cellsAxial + j, i along phi (0..N_phi-1), j along z (from -L/2).
#include <vector>

#include "core/film/FilmKinematics.h"

namespace rotorsim {

struct FilmResult {
  int cellsCircumferential = 0, cellsAxial = 0;
  std::vector<double> pressure;  // p [Pa, absolute]
  std::vector<double> fraction;  // lubricant fraction F [-] (theta for Elrod)
  std::vector<double> gap;       // film thickness h [m]
  std::vector<unsigned char> supplyCell;  // 1 where a groove or hole holds the pressure

  Vec2 forceOnInner, forceOnOuter;  // integral of (p - p_amb) over the surfaces [N]
  double torqueOnInner = 0.0;  // friction torque on the inner body about its centre [N m]
  double torqueOnOuter = 0.0;  // friction torque on the outer body about its centre [N m]
  double sideFlow = 0.0;       // volume flow out over both free edges [m^3/s]
  double supplyFlow = 0.0;     // volume flow into the film from all supply cells [m^3/s]
  double grooveFlow = 0.0;     // of which through grooves [m^3/s]
  double holeFlow = 0.0;       // of which through holes [m^3/s]
  double storageRate = 0.0;    // d/dt of the oil volume in the film [m^3/s]
  double minGap = 0.0;         // h_min [m]
  double maxPressure = 0.0;    // p_max [Pa, absolute]
  double minFraction = 1.0;    // F_min [-] over the cells that are not held by a supply
  // The same over fixed patches of the film instead of one cell (core/film/FilmPatches.h):
  // what converges as the grid is refined.
  double minPatchFraction = 1.0;   // [-]
  double maxPatchPressure = 0.0;   // [Pa, absolute]
  int newtonIterations = 0;
  bool converged = false;
  double residualNorm = 0.0;   // max scaled cell residual at the end
};

}  // namespace rotorsim
