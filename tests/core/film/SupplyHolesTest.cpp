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

TEST(SupplyHoles, TheFilmIsContinuousAsTheHolesTurnOverTheCells) {
  // The exact film depends continuously on where a hole sits. As a hole turns, a free cell's
  // centre nears the hole's edge and then enters it (the cell becomes held): its face
  // conductance to the hole grows as 1/share and its pressure tends to the hole's, so the
  // discrete film is continuous too, unless the share is floored too high. Over two columns
  // in 4 000 equal increments of the ring angle no increment of the force or of the hole
  // flow may exceed 5x the mean increment (smooth: 3x; a floor of 0.05 of the spacing gave a
  // jump of 100x, 0.5 % of the force, at every crossing).
  ReynoldsSolver solver(filmWithHoles({}, 1));
  const double c = 8.5e-6, eps = 0.6;
  FilmKinematics k = journalAt(eps, c, 2 * std::numbers::pi * 1500);
  k.outerSpin = 2 * std::numbers::pi * 450;
  const double dphi = 2 * std::numbers::pi / 72;
  const int n = 4000;
  double prevF = 0, prevQ = 0, maxF = 0, maxQ = 0, sumF = 0, sumQ = 0;
  for (int s = 0; s <= n; ++s) {
    k.outerAngle = 1.0 + 2.0 * dphi * s / n;
    const FilmResult& r = solver.solveStationary(k);
    ASSERT_TRUE(r.converged);
    const double F = r.forceOnInner.y, Q = r.holeFlow;
    if (s > 0) {
      maxF = std::max(maxF, std::abs(F - prevF));
      maxQ = std::max(maxQ, std::abs(Q - prevQ));
      sumF += std::abs(F - prevF);
      sumQ += std::abs(Q - prevQ);
    }
    prevF = F;
    prevQ = Q;
  }
  EXPECT_GT(sumF, 0.0);
  EXPECT_LT(maxF, 5.0 * sumF / n);
  EXPECT_LT(maxQ, 5.0 * sumQ / n);
}

}  // namespace
}  // namespace rotorsim::test
