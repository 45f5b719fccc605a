// The floating ring's two films together (core/runup/FloatingRingBearing).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/runup/FloatingRingBearing.h"

namespace rotorsim {
namespace {

constexpr double kPi = std::numbers::pi;

// The paper's ring (Table 3), isothermal (one viscosity), supply at 2 bar gauge.
struct PaperRing {
  FilmSpec inner, outer;
  PaperRing(CavitationModel model, double viscosity) {
    for (FilmSpec* s : {&inner, &outer}) {
      s->model = model;
      s->viscosity = viscosity;
      s->temperature = 333.15;
    }
    inner.radius = 3.75e-3;
    inner.length = 5e-3;
    inner.clearance = 8.5e-6;
    inner.cellsCircumferential = 64;
    inner.cellsAxial = 16;
    SupplyHoles holes;
    holes.count = 6;
    holes.diameter = 1.5e-3;
    holes.pressure = inner.ambientPressure + 2e5;
    inner.supply.holes.push_back(holes);
    outer.radius = 0.5 * 12.93e-3;
    outer.length = 8e-3;
    outer.clearance = 30e-6;
    outer.cellsCircumferential = 64;
    outer.cellsAxial = 16;
    CircumferentialGroove groove;
    groove.width = 1.5e-3;
    groove.pressure = outer.ambientPressure + 2e5;
    outer.supply.circumferentialGrooves.push_back(groove);
  }
};

TEST(FloatingRingBearing, ConcentricRingSpeedMatchesPetroffTorqueBalance) {
  // Concentric, isothermal: both films are Petroff films, M = 2 pi mu R^3 L dw / c, and the
  // ring settles where they balance: w_R / W = 1 / (1 + (R_o^3 L_o c_i) / (R_i^3 L_i c_o))
  // (N. P. Petroff, 1883; the floating-ring balance as in Shaw & Nussdorfer, NACA Rep. 866,
  // 1947). The torque on the ring is linear in w_R here, so two evaluations find its zero.
  PaperRing p(CavitationModel::TwoPhase, 0.012);
  FloatingRingBearing bearing(p.inner, p.outer, 5.46e-3, 1.53e-7, {0.0, 0.0});
  BodyMotion journal, ring;
  journal.spin = 2 * kPi * 1500;
  auto torqueAt = [&](double ratio) {
    ring.spin = ratio * journal.spin;
    return bearing.solveStationary(journal, ring).torqueOnRing;
  };
  const double r1 = 0.2, r2 = 0.4, t1 = torqueAt(r1), t2 = torqueAt(r2);
  EXPECT_GT(t1, 0.0);  // a slow ring is driven
  EXPECT_LT(t2, 0.0);  // a fast ring is braked
  const double ratio = r1 - t1 * (r2 - r1) / (t2 - t1);
  const double Ri = 3.75e-3, Li = 5e-3, ci = 8.5e-6, Ro = 0.5 * 12.93e-3, Lo = 8e-3, co = 30e-6;
  const double petroff = 1.0 / (1.0 + (Ro * Ro * Ro * Lo * ci) / (Ri * Ri * Ri * Li * co));
  // The film torques use each surface's own radius (ring bore R_i + c_i): 0.2 % apart.
  EXPECT_NEAR(ratio / petroff, 1.0, 5e-3) << "ratio " << ratio << ", Petroff " << petroff;
  EXPECT_EQ(bearing.innerFilm().minFraction, 1.0);  // full films, as Petroff assumes
  // Concentric: no net film force, the ring only feels its weight (zero here).
  EXPECT_NEAR(bearing.step(journal, ring, 1e-6).forceOnJournal.x, 0.0, 1e-6);
}

TEST(FloatingRingBearing, StepFromTheStationaryStateKeepsItsLoads) {
  // A film at its stationary state, stepped with unchanged kinematics, stays there for any
  // dt: the stored history is that state (backward Euler's fixed point).
  PaperRing p(CavitationModel::TwoPhase, 0.0107);
  FloatingRingBearing bearing(p.inner, p.outer, 5.46e-3, 1.53e-7, {0.0, -9.81});
  BodyMotion journal, ring;
  journal.spin = 2 * kPi * 2000;
  ring.spin = 0.3 * journal.spin;
  journal.position = {3e-6, -4e-6};  // eps_i = 0.59 against the ring at
  ring.position = {5e-6, -12e-6};    // eps_o = 0.43 in the housing: both films cavitate
  const FloatingRingLoads s = bearing.solveStationary(journal, ring);
  ASSERT_TRUE(s.converged);
  ASSERT_LT(bearing.innerFilm().minFraction, 1.0);
  for (double dt : {1e-7, 1e-5, 1e-3}) {
    const FloatingRingLoads& t = bearing.step(journal, ring, dt);
    ASSERT_TRUE(t.converged);
    const double scale = std::hypot(s.forceOnJournal.x, s.forceOnJournal.y);
    EXPECT_NEAR(t.forceOnJournal.x, s.forceOnJournal.x, 1e-5 * scale) << "dt = " << dt;
    EXPECT_NEAR(t.forceOnJournal.y, s.forceOnJournal.y, 1e-5 * scale) << "dt = " << dt;
    EXPECT_NEAR(t.torqueOnRing, s.torqueOnRing, 1e-5 * std::abs(bearing.innerFilm().torqueOnOuter));
  }
  // Newton's third law across the inner film and the ring's weight in its balance.
  EXPECT_NEAR(s.forceOnRing.y - (-bearing.innerFilm().forceOnInner.y + bearing.outerFilm().forceOnInner.y),
              5.46e-3 * -9.81, 1e-9);
}

}  // namespace
}  // namespace rotorsim
