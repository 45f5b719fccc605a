#pragma once
// One recorded instant (RunSample) and a whole recorded run of them (RunTimeseries). The
// channels they hold are listed once, in core/record/RunChannels.h; every function here
// walks that table.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/record/RunLayout.h"

namespace rotorsim {

// One row of the time series. Size it once with sizedFor() and refill it every sample.
struct RunSample {
  double time = 0.0, rotorSpeed = 0.0;  // [s], [Hz]
  std::vector<double> dof, ringSpeed;   // n_dof, n_rings [Hz]
  // n_dof, the time derivative of each dof [m/s, rad/s]: with dof at both ends of a sample
  // interval, the cubic Hermite interpolant between samples (smooth orbits, RunOrbit.h).
  std::vector<double> dofVelocity;
  std::vector<double> filmForceX, filmForceY, torqueInner, torqueOuter;  // n_films
  std::vector<double> minGap, maxPressure, minFraction;                   // n_films
  std::vector<double> minPatchFraction, maxPatchPressure;  // n_films, over fixed patches (core/film/FilmPatches.h)
  std::vector<std::uint8_t> contact;                                      // n_films
  std::vector<double> clearance;  // n_films, operating radial clearance [m]
  std::vector<double> viscosity;  // n_films, operating dynamic viscosity [Pa s]
  std::vector<double> temperature;  // n_films, operating film temperature [K]
  std::vector<double> ringTemperature, shaftTemperature, housingTemperature;  // n_rings: the bearing's solids [K]
  static RunSample sizedFor(const RunLayout& layout);
};

// The whole time series, row-major 2-D arrays (sample k, column c at k * columns + c).
struct RunTimeseries {
  std::size_t samples = 0;
  std::vector<double> time, rotorSpeed;
  std::vector<double> dof, ringSpeed;
  std::vector<double> dofVelocity;  // empty when the file has none (format < 3)
  std::vector<double> filmForceX, filmForceY, torqueInner, torqueOuter;
  std::vector<double> minGap, maxPressure, minFraction;
  std::vector<double> minPatchFraction, maxPatchPressure;  // empty when the file has none (format < 4)
  std::vector<std::uint8_t> contact;
  std::vector<double> clearance;  // empty when the file has no clearance_m
  // Empty when the file has none (format < 3).
  std::vector<double> viscosity, temperature;
  std::vector<double> ringTemperature, shaftTemperature, housingTemperature;
};

// Row k of a time series into a sized sample (RunSample::sizedFor), and a sample appended
// to an in-memory time series: the two directions between rows and series. A channel the
// series does not hold (an optional one, empty) leaves the sample's values as they are.
void sampleAt(const RunTimeseries& series, std::size_t k, RunSample& out);
void appendSample(RunTimeseries& series, const RunSample& sample);

// Column c of a row-major [samples x columns] array.
std::vector<double> columnOf(const std::vector<double>& table, std::size_t samples,
                             std::size_t columns, std::size_t c);

}  // namespace rotorsim
