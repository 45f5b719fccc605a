// The prescribed speed of a run-up against closed forms: Omega = Omega_0 + a t and
// phi = Omega_0 t + a t^2 / 2 for a linear ramp (paper Sect. 3: 333 -> 3000 Hz in 5 s), and the
// trapezoid rule, exact for a piecewise-linear speed, for a table.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/InputError.h"
#include "core/runup/RunUpProfile.h"

namespace rotorsim {
namespace {

constexpr double twoPi = 2.0 * std::numbers::pi;

TEST(RunUpProfile, RampMatchesClosedForm) {
  const RunUpProfile ramp = RunUpProfile::linearRamp();  // paper: 333 -> 3000 Hz in 5 s
  const double w0 = twoPi * 333.0, w1 = twoPi * 3000.0, a = (w1 - w0) / 5.0;
  for (double t : {0.0, 1e-6, 0.1234, 1.0, 2.5, 3.999, 4.9999999, 5.0}) {
    const double phi = w0 * t + 0.5 * a * t * t;
    EXPECT_NEAR(ramp.angle(t), phi, 1e-12 * std::max(phi, 1e-300)) << t;
    EXPECT_NEAR(ramp.speed(t), w0 + a * t, 1e-12 * w1) << t;
    if (t < 5.0) {
      EXPECT_NEAR(ramp.acceleration(t), a, 1e-12 * a) << t;
    }
  }
  // Constant speed beyond the ends: phi grows linearly with the end speed.
  const double phiEnd = w0 * 5.0 + 0.5 * a * 25.0;
  EXPECT_NEAR(ramp.angle(7.0), phiEnd + 2.0 * w1, 1e-12 * phiEnd);
  EXPECT_DOUBLE_EQ(ramp.speed(7.0), w1);
  EXPECT_EQ(ramp.acceleration(7.0), 0.0);
  EXPECT_NEAR(ramp.angle(-0.5), -0.5 * w0, 1e-12 * w0);
  EXPECT_DOUBLE_EQ(ramp.speed(-0.5), w0);
  EXPECT_EQ(ramp.acceleration(-0.5), 0.0);
}

TEST(RunUpProfile, TwoPointTableEqualsRamp) {
  const RunUpProfile ramp = RunUpProfile::linearRamp(100.0, 900.0, 2.0);
  const RunUpProfile table = RunUpProfile::table({0.0, 2.0}, {100.0, 900.0});
  for (double t = -1.0; t <= 3.0; t += 0.0137) {
    EXPECT_NEAR(table.speed(t), ramp.speed(t), 1e-12 * ramp.speed(t));
    EXPECT_NEAR(table.acceleration(t), ramp.acceleration(t), 1e-9);
    EXPECT_NEAR(table.angle(t), ramp.angle(t), 1e-12 * std::abs(ramp.angle(t)) + 1e-15);
  }
}

TEST(RunUpProfile, TableStartingLaterIntegratesFromZero) {
  // Speed held at 100 Hz until t = 1 s, then 100 -> 500 Hz up to 3 s.
  // phi(t) = 2 pi [100 t] for t <= 1; 2 pi [100 + 100 (t-1) + 100 (t-1)^2] up to 3 (a = 200 Hz/s).
  const RunUpProfile p = RunUpProfile::table({1.0, 3.0}, {100.0, 500.0});
  EXPECT_NEAR(p.angle(0.5), twoPi * 50.0, 1e-12 * twoPi * 50.0);
  const double tau = 1.7;
  const double phi = twoPi * (100.0 + 100.0 * tau + 100.0 * tau * tau);
  EXPECT_NEAR(p.angle(1.0 + tau), phi, 1e-12 * phi);
  EXPECT_NEAR(p.acceleration(2.0), twoPi * 200.0, 1e-9);
}

TEST(RunUpProfile, TableIsContinuousAtKnotsAndIntegratesByTrapezoids) {
  const std::vector<double> t{0.0, 1.0, 2.5, 4.0};
  const std::vector<double> f{0.0, 100.0, 100.0, 50.0};
  const RunUpProfile p = RunUpProfile::table(t, f);
  const double eps = 1e-9;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double tk = t[k];
    // Speed and angle continuous: jumps across a knot are O(eps) (speed: |a| eps, angle: Omega eps).
    EXPECT_NEAR(p.speed(tk + eps), p.speed(tk - eps), twoPi * 100.0 * 2.0 * eps + 1e-9) << tk;
    EXPECT_NEAR(p.angle(tk + eps), p.angle(tk - eps), twoPi * 100.0 * 2.0 * eps + 1e-9) << tk;
    EXPECT_NEAR(p.speed(tk), twoPi * f[k], 1e-12 * twoPi * 100.0) << tk;
  }
  // Trapezoids by hand: 0.5*100*1 + 100*1.5 + 0.5*(100+50)*1.5 = 312.5 revolutions.
  EXPECT_NEAR(p.angle(4.0), twoPi * 312.5, 1e-12 * twoPi * 312.5);
  // dphi/dt = Omega: central difference inside a piece (error O(h^2) * a = 0 for linear Omega).
  const double h = 1e-4;
  for (double tm : {0.3, 1.7, 3.3}) {
    EXPECT_NEAR((p.angle(tm + h) - p.angle(tm - h)) / (2 * h), p.speed(tm), 1e-6 * p.speed(tm));
  }
  EXPECT_NEAR(p.acceleration(3.0), twoPi * (50.0 - 100.0) / 1.5, 1e-9);
}

void expectInputError(auto make, const std::string& key) {
  try {
    make();
    ADD_FAILURE() << "no InputError for " << key;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(key), std::string::npos) << m;
    EXPECT_NE(m.find("must be"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(RunUpProfile, BadInputIsAnInputError) {
  expectInputError([] { RunUpProfile::linearRamp(333, 3000, -5.0); }, "runup.duration");
  expectInputError([] { RunUpProfile::linearRamp(333, 3000, 0.0); }, "runup.duration");
  expectInputError([] { RunUpProfile::linearRamp(-1.0, 3000, 5.0); }, "runup.from");
  expectInputError([] { RunUpProfile::linearRamp(333, NAN, 5.0); }, "runup.to");
  expectInputError([] { RunUpProfile::table({0, 1, 1}, {1, 2, 3}); }, "row 3: time");
  expectInputError([] { RunUpProfile::table({0, 2, 1}, {1, 2, 3}); }, "row 3: time");
  expectInputError([] { RunUpProfile::table({0, 1}, {1, -2}); }, "row 2: speed");
  expectInputError([] { RunUpProfile::table({0}, {1}); }, "runup.table");
  expectInputError([] { RunUpProfile::table({0, 1}, {1}); }, "runup.table");
}

}  // namespace
}  // namespace rotorsim
