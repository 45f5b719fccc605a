#pragma once
// The one list of a run's channels. Each entry says what the channel is called (its dataset
// in run.h5's /timeseries), its unit, how many columns it has (one per sample, dof, ring or
// film), since which run-file format it exists, its column in timeseries.csv, and where its
// values live in RunSample and RunTimeseries. Sizing a sample, copying between samples and
// series, the run-file writer and reader, the reader's consistency check and timeseries.csv
// all walk this table: a new channel is its member in RunSample and RunTimeseries and one
// line here (and, when the run-up fills it, its source in core/runup/RunUpSimulation.cpp).
#include <cstddef>
#include <cstdint>
#include <span>
#include <tuple>
#include <utility>
#include <vector>

#include "core/record/RunSeries.h"

namespace rotorsim {

enum class ChannelShape {
  PerSample,  // one value per sample (a rank-1 dataset)
  PerDof,     // one column per RunLayout::dofNames entry
  PerRing,    // one column per ring
  PerFilm     // one column per film
};

// The oldest run-file format a reader accepts; channels newer than it may be missing.
inline constexpr int kOldestRunFormat = 1;

// A channel stored as Value (double, or std::uint8_t for flags); SampleValue is its member's
// type in RunSample (double for a per-sample channel, else std::vector<Value>).
template <class SampleValue, class Value>
struct RunChannel {
  using value_type = Value;
  const char* name;       // dataset name in /timeseries
  const char* unit;
  ChannelShape shape;
  int sinceFormat;        // first run-file format that has it; older files may lack it
  // timeseries.csv: the column name (per sample), or the suffix after the dof, ring or film
  // name (the CSV holds the chosen dofs only); nullptr = not in the CSV.
  const char* csvColumn;
  SampleValue RunSample::*inSample;
  std::vector<Value> RunTimeseries::*inSeries;

  bool optional() const { return sinceFormat > kOldestRunFormat; }
};

// In file order (which is also the order of timeseries.csv's columns within a film).
inline constexpr std::tuple kRunChannels{
    RunChannel<double, double>{"time_s", "s", ChannelShape::PerSample, 1, "time_s",
                               &RunSample::time, &RunTimeseries::time},
    RunChannel<double, double>{"rotor_speed_Hz", "Hz", ChannelShape::PerSample, 1, "rotor_speed_Hz",
                               &RunSample::rotorSpeed, &RunTimeseries::rotorSpeed},
    RunChannel<std::vector<double>, double>{"dof", "m, rad", ChannelShape::PerDof, 1, "",
                                            &RunSample::dof, &RunTimeseries::dof},
    RunChannel<std::vector<double>, double>{"dof_velocity", "m/s, rad/s", ChannelShape::PerDof, 3, nullptr,
                                            &RunSample::dofVelocity, &RunTimeseries::dofVelocity},
    RunChannel<std::vector<double>, double>{"ring_speed_Hz", "Hz", ChannelShape::PerRing, 1, ".speed_Hz",
                                            &RunSample::ringSpeed, &RunTimeseries::ringSpeed},
    RunChannel<std::vector<double>, double>{"film_force_x_N", "N", ChannelShape::PerFilm, 1, ".force_x_N",
                                            &RunSample::filmForceX, &RunTimeseries::filmForceX},
    RunChannel<std::vector<double>, double>{"film_force_y_N", "N", ChannelShape::PerFilm, 1, ".force_y_N",
                                            &RunSample::filmForceY, &RunTimeseries::filmForceY},
    RunChannel<std::vector<double>, double>{"torque_inner_Nm", "N m", ChannelShape::PerFilm, 1, nullptr,
                                            &RunSample::torqueInner, &RunTimeseries::torqueInner},
    RunChannel<std::vector<double>, double>{"torque_outer_Nm", "N m", ChannelShape::PerFilm, 1, nullptr,
                                            &RunSample::torqueOuter, &RunTimeseries::torqueOuter},
    RunChannel<std::vector<double>, double>{"h_min_m", "m", ChannelShape::PerFilm, 1, ".h_min_m",
                                            &RunSample::minGap, &RunTimeseries::minGap},
    RunChannel<std::vector<double>, double>{"p_max_Pa", "Pa", ChannelShape::PerFilm, 1, ".p_max_Pa",
                                            &RunSample::maxPressure, &RunTimeseries::maxPressure},
    RunChannel<std::vector<double>, double>{"F_min", "-", ChannelShape::PerFilm, 1, ".F_min",
                                            &RunSample::minFraction, &RunTimeseries::minFraction},
    RunChannel<std::vector<double>, double>{"F_min_patch", "-", ChannelShape::PerFilm, 4, ".F_min_patch",
                                            &RunSample::minPatchFraction, &RunTimeseries::minPatchFraction},
    RunChannel<std::vector<double>, double>{"p_max_patch_Pa", "Pa", ChannelShape::PerFilm, 4, ".p_max_patch_Pa",
                                            &RunSample::maxPatchPressure, &RunTimeseries::maxPatchPressure},
    RunChannel<std::vector<std::uint8_t>, std::uint8_t>{"contact", "-", ChannelShape::PerFilm, 1, ".contact",
                                                        &RunSample::contact, &RunTimeseries::contact},
    RunChannel<std::vector<double>, double>{"clearance_m", "m", ChannelShape::PerFilm, 2, ".clearance_m",
                                            &RunSample::clearance, &RunTimeseries::clearance},
    RunChannel<std::vector<double>, double>{"viscosity_Pa_s", "Pa s", ChannelShape::PerFilm, 3, ".viscosity_Pa_s",
                                            &RunSample::viscosity, &RunTimeseries::viscosity},
    RunChannel<std::vector<double>, double>{"temperature_K", "K", ChannelShape::PerFilm, 3, ".temperature_K",
                                            &RunSample::temperature, &RunTimeseries::temperature},
    RunChannel<std::vector<double>, double>{"ring_temperature_K", "K", ChannelShape::PerRing, 3, nullptr,
                                            &RunSample::ringTemperature, &RunTimeseries::ringTemperature},
    RunChannel<std::vector<double>, double>{"shaft_temperature_K", "K", ChannelShape::PerRing, 3, nullptr,
                                            &RunSample::shaftTemperature, &RunTimeseries::shaftTemperature},
    RunChannel<std::vector<double>, double>{"housing_temperature_K", "K", ChannelShape::PerRing, 3, nullptr,
                                            &RunSample::housingTemperature, &RunTimeseries::housingTemperature},
};

inline constexpr std::size_t kRunChannelCount = std::tuple_size_v<decltype(kRunChannels)>;

// Calls f(channel, index) for every channel, in file order.
template <class F>
constexpr void forEachRunChannel(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f(std::get<I>(kRunChannels), I), ...);
  }(std::make_index_sequence<kRunChannelCount>{});
}

// Columns of a channel of this shape in a layout (1 for a per-sample channel).
std::size_t columnsOf(ChannelShape shape, const RunLayout& layout);

// A sample's values of one channel as a span: one value for a per-sample channel.
inline std::span<double> valuesIn(double& v) { return {&v, 1}; }
inline std::span<const double> valuesIn(const double& v) { return {&v, 1}; }
template <class T>
std::span<T> valuesIn(std::vector<T>& v) { return v; }
template <class T>
std::span<const T> valuesIn(const std::vector<T>& v) { return v; }

}  // namespace rotorsim
