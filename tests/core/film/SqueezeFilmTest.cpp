// Pure squeeze, no rotation, full 2-pi film: the finite-volume solver at small L/D against
// the short-bearing squeeze damping C_rr = (eta R L^3 / c^3) pi (1 + 2 eps^2) / (1 - eps^2)^2.5.
// Source: Booker, "Squeeze films and bearing dynamics", CRC Handbook of Lubrication Vol. II
// (1983); also San Andrés, "Squeeze film dampers", lecture notes (2010), Eq. (19).
// The film never cavitates here because the ambient pressure (10 MPa) is far above the
// squeeze pressures: the two-phase model then solves the plain (full-film) Reynolds equation.
#include <gtest/gtest.h>

#include "tests/core/film/FilmTestSupport.h"

namespace rotorsim::test {
namespace {

TEST(SqueezeFilm, RadialDampingMatchesShortBearingClosedForm) {
  const double D = 0.05, L = D / 16, c = 100e-6, eta = 0.01;
  for (double eps : {0.0, 0.3, 0.6}) {
    FilmSpec spec = plainBearing(CavitationModel::TwoPhase, D, L, c, eta, 180, 16);
    spec.ambientPressure = 10e6;
    ReynoldsSolver solver(spec);
    const double velocity = 1e-4;  // journal moving along +x, towards the minimum gap
    const FilmResult& r = solver.solveStationary(journalAt(eps, c, 0.0, velocity));
    ASSERT_TRUE(r.converged);
    EXPECT_EQ(r.minFraction, 1.0);  // full film
    const double R = 0.5 * D;
    const double Crr = eta * R * L * L * L / (c * c * c) * std::numbers::pi * (1 + 2 * eps * eps) /
                       std::pow(1 - eps * eps, 2.5);
    EXPECT_NEAR(-r.forceOnInner.x / (Crr * velocity), 1.0, 0.02) << "eps = " << eps;
    EXPECT_NEAR(r.forceOnInner.y / (Crr * velocity), 0.0, 1e-6) << "no cross force in pure squeeze";
  }
}

TEST(SqueezeFilm, TangentialDampingMatchesShortBearingClosedForm) {
  // C_tt = (eta R L^3 / c^3) pi / (1 - eps^2)^1.5 for a velocity normal to the line of centres.
  const double D = 0.05, L = D / 16, c = 100e-6, eta = 0.01, eps = 0.4;
  FilmSpec spec = plainBearing(CavitationModel::TwoPhase, D, L, c, eta, 180, 16);
  spec.ambientPressure = 10e6;
  ReynoldsSolver solver(spec);
  FilmKinematics k = journalAt(eps, c, 0.0);
  k.innerVelocity = {0.0, 1e-4};
  const FilmResult& r = solver.solveStationary(k);
  const double R = 0.5 * D;
  const double Ctt = eta * R * L * L * L / (c * c * c) * std::numbers::pi / std::pow(1 - eps * eps, 1.5);
  EXPECT_NEAR(-r.forceOnInner.y / (Ctt * 1e-4), 1.0, 0.02);
}

}  // namespace
}  // namespace rotorsim::test
