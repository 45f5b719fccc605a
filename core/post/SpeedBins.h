#pragma once
// A per-sample channel of a run-up summarised over rotor speed: bins of fixed width, with
// the maximum (the paper's Fig. 12 plots the maximum eccentricity), mean and minimum per
// bin; and the extremum of a whole run-up with where it occurred (e.g. the minimum
// lubricant fraction per film, paper Fig. 13: F_i = 0.85, F_a = 0.92 at 2415 Hz).
#include <cstddef>
#include <span>
#include <vector>

namespace rotorsim {

struct SpeedBins {
  double width = 0.0;                   // [Hz]
  std::vector<double> from, to;         // bin limits [Hz]; only bins holding samples
  std::vector<double> max, mean, min;   // of the channel in the bin
  std::vector<std::size_t> count;       // samples in the bin
  std::vector<double> speed;            // mean rotor speed of the bin's samples [Hz] (where to plot it)
};

// Bins [k w, (k+1) w) of rotor speed; empty bins are left out. std::invalid_argument on
// length mismatch or width <= 0.
SpeedBins binOverSpeed(std::span<const double> rotorSpeedHz, std::span<const double> value,
                       double binWidthHz);

struct ChannelExtremum {
  double value = 0.0, time = 0.0, rotorSpeed = 0.0;
  std::size_t index = 0;
  bool found = false;
};

// Smallest value of a channel (first occurrence) with its time [s] and rotor speed [Hz].
ChannelExtremum channelMinimum(std::span<const double> value, std::span<const double> time,
                               std::span<const double> rotorSpeedHz);

// Element-wise a / b (e.g. ring speed ratio omega_R / Omega).
std::vector<double> ratio(std::span<const double> a, std::span<const double> b);

}  // namespace rotorsim
