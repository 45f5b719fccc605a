// Half-Sommerfeld finite-volume solution against the long-bearing (Sommerfeld, with the
// Gümbel half-film condition) closed form, approached as L/D grows. Source: A. Sommerfeld,
// Z. Math. Phys. 50 (1904) 97-155; half-Sommerfeld (Gümbel) components as in Hamrock,
// Schmid & Jacobson, "Fundamentals of Fluid Film Lubrication" (2004), Ch. 10:
//   W_r = 12 eta w R^3 L eps^2 / (c^2 (2 + eps^2)(1 - eps^2))
//   W_t = 6 pi eta w R^3 L eps / (c^2 (2 + eps^2) sqrt(1 - eps^2))
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "tests/core/film/FilmTestSupport.h"

namespace rotorsim::test {
namespace {

double longBearingLoad(double eta, double w, double R, double L, double c, double eps) {
  const double Wr = 12 * eta * w * R * R * R * L * eps * eps / (c * c * (2 + eps * eps) * (1 - eps * eps));
  const double Wt = 6 * std::numbers::pi * eta * w * R * R * R * L * eps /
                    (c * c * (2 + eps * eps) * std::sqrt(1 - eps * eps));
  return std::hypot(Wr, Wt);
}

TEST(LongBearing, HalfSommerfeldLoadExtrapolatesToGuembelAsLOverDGrows) {
  const double D = 0.05, c = 50e-6, eta = 0.02, w = 2 * std::numbers::pi * 50, eps = 0.5;
  // End leakage lowers a finite bearing's load per length by a term that falls like D/L
  // (the pressure relaxes to ambient within about a diameter of each edge). So the ratio to
  // the long-bearing load must rise monotonically with L/D, and its Richardson
  // extrapolation in D/L from L/D = 8 and 16 must land on the closed form.
  std::vector<double> ratio;
  for (double lOverD : {4.0, 8.0, 16.0}) {
    const double L = lOverD * D;
    const int nz = static_cast<int>(8 * lOverD);
    ReynoldsSolver solver(plainBearing(CavitationModel::HalfSommerfeld, D, L, c, eta, 128, nz));
    const FilmResult& r = solver.solveStationary(journalAt(eps, c, w));
    ASSERT_TRUE(r.converged);
    const double W = std::hypot(r.forceOnInner.x, r.forceOnInner.y);
    ratio.push_back(W / longBearingLoad(eta, w, 0.5 * D, L, c, eps));
    std::printf("L/D = %4.0f: W / W_Guembel = %.4f\n", lOverD, ratio.back());
  }
  EXPECT_LT(ratio[0], ratio[1]);
  EXPECT_LT(ratio[1], ratio[2]);
  const double extrapolated = 2.0 * ratio[2] - ratio[1];
  EXPECT_NEAR(extrapolated, 1.0, 0.01);
}

}  // namespace
}  // namespace rotorsim::test
