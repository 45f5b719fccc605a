// The limit dt -> 0 of a transient step: the lubricant fraction cannot change in no time,
// so F must stay at the previous step's F (backward Euler's storage term dominates), and
// Newton must still converge (an integrator's first stage evaluates the film there).
#include <gtest/gtest.h>

#include "tests/core/film/FilmTestSupport.h"

namespace rotorsim::test {
namespace {

TEST(ShortSteps, FractionFreezesAndNewtonConvergesAsDtVanishes) {
  const FilmSpec spec = withPaperHoles(plainBearing(CavitationModel::TwoPhase, 7.5e-3, 5e-3, 8.5e-6, 0.0107, 64, 16));
  ReynoldsSolver solver(spec);
  FilmKinematics k = journalAt(0.6, 8.5e-6, 2 * std::numbers::pi * 1500);
  k.outerSpin = 2 * std::numbers::pi * 450;
  const std::vector<double> before = solver.solveStationary(k).fraction;  // cavitated, F_min < 1
  ASSERT_LT(solver.result().minFraction, 0.9);
  k.innerVelocity = {0.0, 0.3};  // the journal starts to move: without the storage term F would change
  for (double dt : {1e-9, 1e-12, 1e-15}) {
    const FilmResult& r = solver.step(k, dt);
    EXPECT_TRUE(r.converged) << "dt = " << dt;
    double change = 0.0;
    for (size_t i = 0; i < before.size(); ++i) change = std::max(change, std::abs(r.fraction[i] - before[i]));
    // A change of F in time dt is bounded by the transport rate ~ U_m / dx ~ 1e4 1/s.
    EXPECT_LT(change, 1e5 * dt + 1e-9) << "dt = " << dt;
  }
}

}  // namespace
}  // namespace rotorsim::test
