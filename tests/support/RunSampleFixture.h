#pragma once
// A run layout with dofs, two rings and two films of different grids, and sample k of a test
// run on it: every value a distinct, non-round function of k and the column, so a swapped
// column or an off-by-one row cannot pass. Shared by the record's and the run file's tests.
#include <cmath>
#include <cstdint>

#include "core/record/RunLayout.h"
#include "core/record/RunSeries.h"

namespace rotorsim {

inline RunLayout testLayout() {
  RunLayout l;
  l.dofNames = {"S2.x", "S2.y", "B1.theta_x"};
  l.ringNames = {"B1.ring", "B2.ring"};
  l.filmNames = {"B1.inner", "B1.outer"};
  l.filmCellsCircumferential = {8, 6};
  l.filmCellsAxial = {4, 3};
  l.sampleRate = 20000.0;
  l.fieldInterval = 1e-3;
  return l;
}

inline void fillSample(RunSample& s, int k, double offset = 0.0) {
  s.time = k / 20000.0;
  s.rotorSpeed = 333.0 + 0.1 * k + offset;
  for (std::size_t c = 0; c < s.dof.size(); ++c) s.dof[c] = std::sin(0.1 * k + c) * 1e-6 + offset;
  for (std::size_t c = 0; c < s.ringSpeed.size(); ++c) s.ringSpeed[c] = 100.0 + k + 0.5 * c;
  for (std::size_t f = 0; f < s.filmForceX.size(); ++f) {
    s.filmForceX[f] = 1.5 * k + f;
    s.filmForceY[f] = -2.5 * k - f;
    s.torqueInner[f] = 1e-4 * k + f;
    s.torqueOuter[f] = -1e-4 * k - f;
    s.minGap[f] = 1e-6 / (1 + k + f);
    s.maxPressure[f] = 1e5 * (1 + k) + f;
    s.minFraction[f] = 1.0 - 1e-3 * k - 0.1 * f;
    s.minPatchFraction[f] = 1.0 - 5e-4 * k - 0.05 * f;
    s.maxPatchPressure[f] = 5e4 * (1 + k) + f;
    s.contact[f] = static_cast<std::uint8_t>((k + f) % 2);
    s.clearance[f] = 8.5e-6 * (1.0 - 1e-4 * k) + 1e-6 * f;
  }
}

}  // namespace rotorsim
