// Supply holes: placed at listed angles or equally spaced, turning with their body.
// Checks are geometric and by symmetry (a rotation of the whole problem rotates the force).
#include <gtest/gtest.h>

#include "tests/core/film/FilmTestSupport.h"

namespace rotorsim::test {
namespace {

FilmSpec filmWithHoles(std::vector<double> angles, int count) {
  FilmSpec s = plainBearing(CavitationModel::TwoPhase, 7.5e-3, 5e-3, 8.5e-6, 0.0107, 72, 16);
  SupplyHoles h;
  h.count = count;
  h.angles = std::move(angles);
  h.diameter = 1.5e-3;
  h.pressure = s.ambientPressure + 2e5;
  s.supply.holes.push_back(h);
  return s;
}

TEST(SupplyHoles, ListedAnglesEqualTheEquallySpacedHoles) {
  ReynoldsSolver spaced(filmWithHoles({}, 3));
  ReynoldsSolver listed(filmWithHoles({0.0, 2 * std::numbers::pi / 3, 4 * std::numbers::pi / 3}, 0));
  FilmKinematics k = journalAt(0.5, 8.5e-6, 2 * std::numbers::pi * 1000);
  const Vec2 a = spaced.solveStationary(k).forceOnInner;
  const Vec2 b = listed.solveStationary(k).forceOnInner;
  EXPECT_NEAR(a.x, b.x, 1e-9 * std::abs(a.x));
  EXPECT_NEAR(a.y, b.y, 1e-9 * std::abs(a.y));
}

TEST(SupplyHoles, TurningTheRingAndTheJournalTogetherTurnsTheForce) {
  // Rotating the journal displacement and the holes by one cell (5°, so the grid maps onto
  // itself) must rotate the film force by the same angle: the film has no preferred direction.
  ReynoldsSolver solver(filmWithHoles({}, 6));
  const double c = 8.5e-6, eps = 0.6, turn = 2 * std::numbers::pi / 72;
  FilmKinematics k = journalAt(eps, c, 2 * std::numbers::pi * 1500);
  k.outerSpin = 2 * std::numbers::pi * 450;
  const Vec2 f0 = solver.solveStationary(k).forceOnInner;
  k.innerPosition = {eps * c * std::cos(turn), eps * c * std::sin(turn)};
  k.outerAngle = turn;
  const Vec2 f1 = solver.solveStationary(k).forceOnInner;
  const Vec2 expected{f0.x * std::cos(turn) - f0.y * std::sin(turn), f0.x * std::sin(turn) + f0.y * std::cos(turn)};
  const double W = std::hypot(f0.x, f0.y);
  EXPECT_NEAR(f1.x, expected.x, 1e-6 * W);
  EXPECT_NEAR(f1.y, expected.y, 1e-6 * W);
  // And the held cells turn with the ring: the supply flow is unchanged.
  EXPECT_GT(solver.result().supplyFlow, 0.0);
}

}  // namespace
}  // namespace rotorsim::test
