#pragma once
// The run-up's state y at a recorded sample: what `rotorsim converge --from RUN` starts a
// window from, so that a late window does not need the run-up to it again.
//
// A sample holds the shaft's physical dofs q and their velocities, the rings' centres, their
// velocities and their spins (core/record/RunSeries.h). The Craig-Bampton basis T has full
// column rank and q = T eta at every sample, so eta = T^+ q gives the reduced coordinates
// back to rounding; the same for eta'. The ring angle (it only places the supply holes) is not
// recorded: it is the trapezoidal integral of the recorded ring speed from the run's start,
// where the initial state sets it to 0 (RunUpSystem::initialState).
#include <cstddef>
#include <vector>

#include "core/record/RunSeries.h"
#include "core/runup/RunUpSimulation.h"

namespace rotorsim {

struct RecordedState {
  double time = 0.0;           // of the sample [s]
  std::vector<double> y;       // the system's state (RunUpSystem's layout)
  double shaftResidual = 0.0;  // |T eta - q| / |q| of the rebuilt shaft coordinates [-]
};

// The state of `sim`'s system at sample k of `series`. InputError if the series' columns do
// not fit the system (a run of another rotor), or if q is not in the span of T (residual
// above 1e-8: the run was made with other shaft data).
RecordedState stateFromRecord(const RunUpSimulation& sim, const RunTimeseries& series, std::size_t k);

}  // namespace rotorsim
