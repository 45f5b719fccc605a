// The convergence study's window outputs (core/post/WindowOutputs) on planted signals whose
// values are known in closed form: a whirl at 0.45X plus a synchronous component sampled over
// whole periods (RMS^2 = (a^2 + b^2)/2 per axis), a circular whirl's radius and frequency
// from the spectrum (Grandke's interpolation: exact for a tone between bins up to leakage),
// ring speed ratio, film extrema and the force's RMS.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/post/WindowOutputs.h"

namespace rotorsim {
namespace {

double valueOf(const std::vector<WindowOutput>& o, const std::string& name) {
  for (const WindowOutput& w : o)
    if (w.name == name) return w.value;
  ADD_FAILURE() << "no output " << name;
  return 0.0;
}

TEST(WindowOutputs, PlantedWhirlUnbalanceRingAndFilms) {
  RunLayout l;
  l.dofNames = {"S2.x", "S2.y", "B1.ring.x", "B1.ring.y"};
  l.ringNames = {"B1"};
  l.filmNames = {"B1.inner", "B1.outer"};
  l.filmCellsCircumferential = {8, 8};
  l.filmCellsAxial = {2, 2};
  l.sampleRate = 10000.0;
  const double rotor = 800.0, whirl = 0.45 * rotor + 3.7;  // between bins (bin 20 Hz)
  const double a = 6e-6, b = 1.5e-6, offset = -4e-6;
  const int n = 500;  // 50 ms: 40 rotor periods, whole
  std::vector<RunSample> w;
  for (int k = 1; k <= n; ++k) {
    RunSample s = RunSample::sizedFor(l);
    s.time = k / l.sampleRate;
    s.rotorSpeed = rotor;
    const double pw = 2 * std::numbers::pi * whirl * s.time, pr = 2 * std::numbers::pi * rotor * s.time;
    s.dof[0] = offset + a * std::cos(pw) + b * std::cos(pr);
    s.dof[1] = offset + a * std::sin(pw) + b * std::sin(pr);
    s.ringSpeed[0] = 0.25 * rotor + 10.0 * std::sin(pr);
    for (int f = 0; f < 2; ++f) {
      s.minFraction[f] = 0.5 + 0.1 * f + 0.2 * std::cos(pw);
      s.minPatchFraction[f] = 0.7 + 0.1 * f + 0.1 * std::cos(pw);
      s.maxPatchPressure[f] = (2e6 + f * 1e6) * (1.0 + 0.25 * std::cos(pw));
      s.minGap[f] = (2e-6 + f * 1e-6) * (1.2 + std::sin(pw));
      s.maxPressure[f] = (3e6 + f * 1e6) * (1.0 + 0.5 * std::cos(pw));
      s.filmForceX[f] = 3.0 * std::cos(pw);
      s.filmForceY[f] = 3.0 * std::sin(pw);
    }
    w.push_back(s);
  }
  const std::vector<WindowOutput> o = windowOutputs(l, w);
  // The whirl is not over whole periods (18.4 of them): its mean is not exactly zero, so
  // allow the leakage of a partial period, |mean| <= a / (2 pi 18.4).
  const double rms = std::sqrt((a * a + b * b) / 2) * 1e6;
  EXPECT_NEAR(valueOf(o, "S2.x_rms"), rms, 0.02 * rms);
  EXPECT_NEAR(valueOf(o, "S2.y_rms"), rms, 0.02 * rms);
  EXPECT_LE(valueOf(o, "S2.x_peak"), (a + b) * 1e6 * 1.01);
  EXPECT_GT(valueOf(o, "S2.x_peak"), (a + b) * 1e6 * 0.9);
  EXPECT_NEAR(valueOf(o, "S2.subsync_frequency"), whirl, 0.5);
  EXPECT_NEAR(valueOf(o, "S2.subsync_amplitude"), a * 1e6, 0.02 * a * 1e6);
  EXPECT_NEAR(valueOf(o, "B1.ring_speed_ratio"), 0.25, 1e-12);
  // Extrema over the samples: cos/sin of a tone sampled finely reach -1 within (pi f/fs)^2/2.
  EXPECT_NEAR(valueOf(o, "B1.inner.F_min"), 0.3, 2e-3);
  EXPECT_NEAR(valueOf(o, "B1.outer.F_min"), 0.4, 2e-3);
  EXPECT_NEAR(valueOf(o, "B1.inner.h_min"), 0.4, 2e-3);
  EXPECT_NEAR(valueOf(o, "B1.outer.p_max"), 6.0, 1e-2);
  EXPECT_NEAR(valueOf(o, "B1.inner.force_rms"), 3.0, 1e-12);
  EXPECT_NEAR(valueOf(o, "B1.inner.F_min_patch"), 0.6, 2e-3);
  EXPECT_NEAR(valueOf(o, "B1.outer.p_max_patch"), 3.75, 1e-2);

  // The same orbit with the whirl 1e-4 of the synchronous part: below the 1 % floor, no peak.
  for (RunSample& s : w) {
    const double pw = 2 * std::numbers::pi * whirl * s.time, pr = 2 * std::numbers::pi * rotor * s.time;
    s.dof[0] = offset + 1.5e-10 * std::cos(pw) + b * std::cos(pr);
    s.dof[1] = offset + 1.5e-10 * std::sin(pw) + b * std::sin(pr);
  }
  const std::vector<WindowOutput> quiet = windowOutputs(l, w);
  EXPECT_EQ(valueOf(quiet, "S2.subsync_frequency"), 0.0);
  EXPECT_EQ(valueOf(quiet, "S2.subsync_amplitude"), 0.0);
}

TEST(WindowOutputs, RefusesTooFewSamples) {
  RunLayout l;
  l.dofNames = {"S2.x", "S2.y"};
  l.sampleRate = 1000.0;
  std::vector<RunSample> w(4, RunSample::sizedFor(l));
  EXPECT_THROW(windowOutputs(l, w), std::invalid_argument);
}

}  // namespace
}  // namespace rotorsim
