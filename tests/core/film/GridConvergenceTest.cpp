// Observed order of convergence of the load under grid refinement (Roache, "Verification
// and Validation in Computational Science and Engineering", 1998, Ch. 5): with three grids
// refined by 2 in each direction, p = log2((W1 - W2) / (W2 - W3)). The Poiseuille fluxes are
// central and the Couette flux uses the exact gap at the face, so the full-film pressure is
// second order; the cavitated zones of the mass-conserving models are first-order upwind
// in F, but their load comes from the full-film zone and stays close to second order.
#include <gtest/gtest.h>

#include "tests/core/film/FilmTestSupport.h"

namespace rotorsim::test {
namespace {

double observedOrder(CavitationModel model, int nphi0, int nz0) {
  const double D = 0.05, L = 0.05, c = 50e-6, eta = 0.02, eps = 0.6;
  double W[3];
  for (int level = 0; level < 3; ++level) {
    FilmSpec spec = plainBearing(model, D, L, c, eta, nphi0 << level, nz0 << level);
    AxialGroove groove;
    groove.angle = std::numbers::pi;
    groove.pressure = spec.ambientPressure;
    if (model != CavitationModel::HalfSommerfeld) spec.supply.axialGrooves.push_back(groove);
    ReynoldsSolver solver(spec);
    const FilmResult& r = solver.solveStationary(journalAt(eps, c, 2 * std::numbers::pi * 50));
    EXPECT_TRUE(r.converged);
    W[level] = std::hypot(r.forceOnInner.x, r.forceOnInner.y);
  }
  return std::log2((W[0] - W[1]) / (W[1] - W[2]));
}

TEST(GridConvergence, HalfSommerfeldLoadIsSecondOrder) {
  EXPECT_NEAR(observedOrder(CavitationModel::HalfSommerfeld, 64, 16), 2.0, 0.3);
}

TEST(GridConvergence, ElrodLoadConvergesAtLeastNearSecondOrder) {
  const double p = observedOrder(CavitationModel::Elrod, 64, 16);
  EXPECT_GT(p, 1.5);
  EXPECT_LT(p, 2.5);
}

TEST(GridConvergence, TwoPhaseLoadConvergesAtLeastNearSecondOrder) {
  const double p = observedOrder(CavitationModel::TwoPhase, 64, 16);
  EXPECT_GT(p, 1.5);
  EXPECT_LT(p, 2.5);
}

}  // namespace
}  // namespace rotorsim::test
