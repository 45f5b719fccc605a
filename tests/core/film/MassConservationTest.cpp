// Mass conservation of the mass-conserving models at steady state: the oil that the
// supply holes deliver leaves over the free edges, to round-off. Conservation law; the
// tolerance (1e-8 of the Couette flux U_m c L) is the acceptance figure.
#include <gtest/gtest.h>

#include "tests/core/film/FilmTestSupport.h"

namespace rotorsim::test {
namespace {

FilmSpec paperInnerFilm(CavitationModel model) {
  // The paper's inner film (Table 3): journal Ø7.5 mm, L = 5 mm, c = 8.5 µm, six Ø1.5 mm
  // holes at 2 bar gauge turning with the ring.
  FilmSpec s = withPaperHoles(plainBearing(model, 7.5e-3, 5e-3, 8.5e-6, 0.0107, 64, 16));
  s.temperature = 353.15;
  return s;
}

class MassConservation : public ::testing::TestWithParam<CavitationModel> {};

TEST_P(MassConservation, SupplyEqualsSideFlowAtSteadyState) {
  for (double eps : {0.3, 0.6, 0.85}) {
    ReynoldsSolver solver(paperInnerFilm(GetParam()));
    FilmKinematics k;
    k.innerPosition = {eps * 8.5e-6 * std::cos(0.7), eps * 8.5e-6 * std::sin(0.7)};
    k.innerSpin = 2 * std::numbers::pi * 1500;
    k.outerSpin = 2 * std::numbers::pi * 450;
    k.outerAngle = 0.2;
    const FilmResult& r = solver.solveStationary(k);
    ASSERT_TRUE(r.converged) << "eps = " << eps;
    const double Um = 0.5 * 3.75e-3 * (k.innerSpin + k.outerSpin);
    const double couette = Um * 8.5e-6 * 5e-3;
    EXPECT_GT(r.supplyFlow, 0.0);
    EXPECT_LT(std::abs(r.supplyFlow - r.sideFlow - r.storageRate) / couette, 1e-8)
        << "eps = " << eps << ": supply " << r.supplyFlow << ", side " << r.sideFlow;
    EXPECT_LT(r.minFraction, 1.0) << "the film must cavitate for this test to mean something";
  }
}

TEST(MassConservation, AColdStartConvergesOnAFineGrid) {
  // The run-up's first film solve: cold oil (315 K, 0.0465 Pa s) at the start speed, 333 Hz
  // journal, 46 Hz ring, eps = 0.3, from the flooded film on a 128x32 grid. Undamped Newton
  // cycled on cells crossing the F(p) kink and neither it nor its pseudo-transient fallback
  // converged (a 256x64 / 128x32 run-up never got past its static equilibrium); the
  // converged film must conserve the holes' oil as above.
  FilmSpec s = withPaperHoles(plainBearing(CavitationModel::TwoPhase, 7.5e-3, 5e-3, 8.452e-6, 0.046483, 128, 32));
  s.temperature = 315.05;
  for (SupplyHoles& h : s.supply.holes) h.pressure = 3.01e5;
  ReynoldsSolver solver(s);
  FilmKinematics k;
  k.innerPosition = {0.3 * 8.452e-6, 0.0};
  k.innerSpin = 2 * std::numbers::pi * 333;
  k.outerSpin = 2 * std::numbers::pi * 45.9;
  const FilmResult& r = solver.solveStationary(k);
  ASSERT_TRUE(r.converged);
  const double couette = 0.5 * 3.75e-3 * (k.innerSpin + k.outerSpin) * 8.452e-6 * 5e-3;
  EXPECT_LT(std::abs(r.supplyFlow - r.sideFlow - r.storageRate) / couette, 1e-8);
  EXPECT_LT(r.minFraction, 1.0);
}

INSTANTIATE_TEST_SUITE_P(MassConservingModels, MassConservation,
                         ::testing::Values(CavitationModel::TwoPhase, CavitationModel::Elrod),
                         [](const auto& info) { return info.param == CavitationModel::TwoPhase ? "TwoPhase" : "Elrod"; });

// Worst |dV/dt - (supply - side flow)| over a whirl, relative to the through-flow, for
// transient steps of length dt; V = sum(F h A) is the oil volume in the film.
double volumeBalanceError(double dt) {
  ReynoldsSolver solver(paperInnerFilm(CavitationModel::TwoPhase));
  FilmKinematics k;
  const double c = 8.5e-6, eps = 0.5, whirl = 2 * std::numbers::pi * 700;
  k.innerSpin = 2 * std::numbers::pi * 1500;
  k.outerSpin = 2 * std::numbers::pi * 450;
  // The holes are held still here: a hole moving onto a new cell fills it at once, a
  // jump of the grid, not of the time discretisation this test measures.
  k.outerAngle = 0.0;
  auto place = [&](double t) {
    k.innerPosition = {eps * c * std::cos(whirl * t), eps * c * std::sin(whirl * t)};
    k.innerVelocity = {-eps * c * whirl * std::sin(whirl * t), eps * c * whirl * std::cos(whirl * t)};
  };
  auto volume = [&](const FilmResult& r) {
    double v = 0.0;
    const double dA = 2 * std::numbers::pi * 3.75e-3 / r.cellsCircumferential * 5e-3 / r.cellsAxial;
    for (size_t i = 0; i < r.fraction.size(); ++i) v += r.fraction[i] * r.gap[i] * dA;
    return v;
  };
  place(0.0);
  double volumePrev = volume(solver.solveStationary(k));
  double worst = 0.0, through = 0.0;
  const int steps = static_cast<int>(std::lround(4e-4 / dt));
  for (int n = 1; n <= steps; ++n) {
    place(n * dt);
    const FilmResult& r = solver.step(k, dt);
    EXPECT_TRUE(r.converged);
    solver.acceptStep();
    const double v = volume(r);
    worst = std::max(worst, std::abs((v - volumePrev) / dt - (r.supplyFlow - r.sideFlow)));
    through = std::max(through, r.sideFlow);
    volumePrev = v;
  }
  return worst / through;
}

TEST(MassConservation, TransientOilVolumeBalanceIsFirstOrderInTime) {
  // The time term h (F - F_old)/dt + F dh/dt conserves the oil volume to O(dt) per step:
  // halving dt must halve the imbalance (observed order 1 +- 0.25), and it is small.
  const double coarse = volumeBalanceError(2e-6), fine = volumeBalanceError(1e-6);
  const double order = std::log2(coarse / fine);
  EXPECT_NEAR(order, 1.0, 0.25) << "errors " << coarse << ", " << fine;
  EXPECT_LT(fine, 5e-3);
}

}  // namespace
}  // namespace rotorsim::test
