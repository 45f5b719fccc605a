#pragma once
// The numbers a convergence study compares between numerical levels, from the samples of
// one time window of a run-up (core/record/RunData.h rows, the window's own samples only):
//
//   <S>.x_rms, <S>.y_rms      RMS of the sensor's displacement about its window mean [um]
//   <S>.x_peak, <S>.y_peak    largest |displacement - mean| in the window [um]
//   <S>.subsync_frequency     the largest peak of the Hann-windowed spectrum (Grandke's
//   <S>.subsync_amplitude     interpolation, core/post/SpectralPeak.h) between 0.1X and
//                             0.8X of the window's mean rotor speed, and at least 3 bins
//                             from DC: where floating-ring whirl and whip live [Hz], [um];
//                             the amplitude is sqrt((a_x^2 + a_y^2)/2), the radius of a
//                             circular whirl; both 0 when the largest peak is below 1 % of
//                             the orbit's RMS radius (no sub-synchronous whirl, only the
//                             spectrum's floor, whose level no refinement converges)
//   <B>.ring_speed_ratio      mean ring speed / mean rotor speed [-]
//   <film>.F_min              smallest lubricant fraction in the window [-]
//   <film>.F_min_patch        the same of the fraction's mean over fixed patches of the film
//                             (core/film/FilmPatches.h): what converges with the grid [-]
//   <film>.h_min              smallest gap [um]
//   <film>.p_max              largest pressure [MPa]
//   <film>.p_max_patch        the same of the pressure's patch means [MPa]
//   <film>.force_rms          RMS of the film force's magnitude [N]
//
// S is the sensor named S2 when there is one, else the first sensor plane.
#include <string>
#include <vector>

#include "core/record/RunData.h"

namespace rotorsim {

struct WindowOutput {
  std::string name, unit;
  double value = 0.0;
};

// Throws std::invalid_argument for fewer than 16 samples or a layout without a sensor.
std::vector<WindowOutput> windowOutputs(const RunLayout& layout, const std::vector<RunSample>& window);

}  // namespace rotorsim
