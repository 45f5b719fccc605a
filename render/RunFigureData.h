#pragma once
// Figure data from a recorded run (core/io/RunFile.h's plain RunData): what `rotorsim
// render --input run.h5` draws. Errors name the run file (InputError).
#include <string>

#include "core/io/RunFile.h"
#include "render/FigureData.h"
#include "render/SyntheticData.h"

namespace rotorsim {

// Ring speed / rotor speed over rotor speed, one line per ring (samples at rest skipped).
LinePlotData ringSpeedFromRun(const RunData& run, const std::string& path);

// Waterfall (core/post computeWaterfall: Hann STFT) of one degree of freedom over the
// run-up; dofName empty = the first dof. Frequencies shown up to 1.25 x the top speed.
SpectrumMap spectrumFromRun(const RunData& run, const std::string& path, const std::string& dofName);

// A recorded field snapshot as a film to draw. The run file stores no film geometry, so
// the axial length is given [m]; the gap is not recorded (no minimum-gap line).
FilmExample filmFromSnapshot(const RunData& run, const std::string& path, int film, const FieldSnapshot& snapshot,
                             double length);

// Index of the film called `name` (empty = 0); InputError listing the run's films.
int filmIndexInRun(const RunData& run, const std::string& path, const std::string& name);

}  // namespace rotorsim
