#pragma once
// Closed-form stand-ins for figures before a run exists, and the deterministic scenes of
// the golden-image tests. Each one is a known physical shape, not noise:
//   ocvirkFilm : Ocvirk's short-bearing pressure (Ocvirk 1952; Hamrock, "Fundamentals of
//                Fluid Film Lubrication", Eq. 13.47), half-Sommerfeld clipped, with the
//                cavitated zone's lubricant fraction from Couette mass flow F = h(pi)/h.
//   whirlOrbits: a synchronous orbit that grows into a half-frequency whirl.
//   runUpSpectrum: 1X through a resonance plus a sub-synchronous whirl branch.
#include "render/FigureData.h"

namespace rotorsim {

struct FilmExample {
  FilmSpec spec;
  FilmResult result;
};

// eccentricity ratio eps at attitude angle (position of h_min, measured in phi) and a
// supply hole at the maximum gap; journal speed omega [rad/s].
FilmExample ocvirkFilm(int cellsCircumferential = 96, int cellsAxial = 24, double eccentricity = 0.6,
                       double minGapAngleDeg = 200.0, double omega = 2 * 3.141592653589793 * 200.0);

OrbitData whirlOrbits(int samples = 1500);
SpectrumMap runUpSpectrum(int slices = 60, int bins = 200, double maxSpeedHz = 1000.0);
LinePlotData eccentricityCurves(int points = 120);
LinePlotData ringSpeedCurves(int points = 120);
DashboardData dashboardExample(double fractionOfRun = 0.7);

}  // namespace rotorsim
