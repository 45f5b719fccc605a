// Patch means of a film's fields (core/film/FilmPatches.h):
// - on a smooth field with a closed-form patch integral, the smallest patch mean of F and the
//   largest of p converge to the exact ones at the midpoint rule's order 2 as the grid goes
//   64x16 -> 128x32 -> 256x64 (the one-cell extremes converge to the field's extremes, which
//   are other numbers: the patch mean is its own, grid-independent quantity);
// - cells held by a supply are out of F's mean and in p's;
// - the short-bearing closed form's patch pressure, summed from its columns without the field,
//   is that of its filled field.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/film/FilmPatches.h"
#include "tests/core/film/FilmTestSupport.h"

namespace rotorsim::test {
namespace {

constexpr double pi = std::numbers::pi;
// F(phi, z) = 0.6 + 0.3 cos(phi - 1) cos(pi z / L), z in [-L/2, L/2], and p = 1e5 + 1e6 (1 - F).
double fieldF(double phi, double zOverL) { return 0.6 + 0.3 * std::cos(phi - 1.0) * std::cos(pi * zOverL); }

FilmResult sampled(int N, int M) {
  FilmResult r;
  r.cellsCircumferential = N;
  r.cellsAxial = M;
  r.pressure.resize(N * M);
  r.fraction.resize(N * M);
  r.supplyCell.assign(N * M, 0);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < M; ++j) {
      const double F = fieldF((i + 0.5) * 2 * pi / N, -0.5 + (j + 0.5) / M);
      r.fraction[i * M + j] = F;
      r.pressure[i * M + j] = 1e5 + 1e6 * (1.0 - F);
    }
  return r;
}

// The exact patch means from the closed-form integral of the separable field.
PatchExtremes exact() {
  PatchExtremes e;
  e.maxPressure = -1e300;
  for (int a = 0; a < kPatchesCircumferential; ++a)
    for (int b = 0; b < kPatchesAxial; ++b) {
      const double p0 = a * 2 * pi / kPatchesCircumferential, p1 = (a + 1) * 2 * pi / kPatchesCircumferential;
      const double z0 = -0.5 + double(b) / kPatchesAxial, z1 = -0.5 + double(b + 1) / kPatchesAxial;
      const double circ = (std::sin(p1 - 1.0) - std::sin(p0 - 1.0)) / (p1 - p0);
      const double axial = (std::sin(pi * z1) - std::sin(pi * z0)) / (pi * (z1 - z0));
      const double mean = 0.6 + 0.3 * circ * axial;
      e.minFraction = std::min(e.minFraction, mean);
      e.maxPressure = std::max(e.maxPressure, 1e5 + 1e6 * (1.0 - mean));
    }
  return e;
}

TEST(FilmPatches, PatchMeansConvergeAtSecondOrderToTheirIntegral) {
  const PatchExtremes ref = exact();
  double errF[3], errP[3];
  for (int level = 0; level < 3; ++level) {
    const int f = 1 << level;
    const PatchExtremes e = patchExtremes(sampled(64 * f, 16 * f));
    errF[level] = std::abs(e.minFraction - ref.minFraction);
    errP[level] = std::abs(e.maxPressure - ref.maxPressure);
  }
  for (int level = 1; level < 3; ++level) {
    EXPECT_NEAR(errF[level - 1] / errF[level], 4.0, 0.3) << "F, level " << level;
    EXPECT_NEAR(errP[level - 1] / errP[level], 4.0, 0.3) << "p, level " << level;
  }
  EXPECT_LT(errF[2], 2e-4 * ref.minFraction);
  EXPECT_LT(errP[2], 2e-4 * ref.maxPressure);
}

TEST(FilmPatches, SupplyCellsAreOutOfTheFractionsMeanOnly) {
  FilmResult r = sampled(64, 16);
  std::fill(r.fraction.begin(), r.fraction.end(), 1.0);
  std::fill(r.pressure.begin(), r.pressure.end(), 2e5);
  // Patch (0, 0) is cells i < 4, j < 4: one held cell at F = 0 (a supply), one free at 0.2.
  r.supplyCell[0] = 1;
  r.fraction[0] = 0.0;
  r.pressure[0] = 3e5;
  r.fraction[1 * 16 + 1] = 0.2;
  const PatchExtremes e = patchExtremes(r);
  EXPECT_DOUBLE_EQ(e.minFraction, (14 * 1.0 + 0.2) / 15);
  EXPECT_DOUBLE_EQ(e.maxPressure, (15 * 2e5 + 3e5) / 16);
}

TEST(FilmPatches, ShortBearingPatchPressureIsThatOfItsField) {
  const double D = 0.04, L = 0.01, c = 40e-6, eta = 0.03;
  ReynoldsSolver solver(plainBearing(CavitationModel::ShortBearing, D, L, c, eta, 64, 16));
  FilmKinematics k = journalAt(0.6, c, 2 * pi * 300);
  k.innerVelocity = {0.002, -0.001};  // a squeeze as well: p > 0 over more than half the film
  const FilmResult& r = solver.step(k, 1e-5);
  const double fromColumns = solver.loads().maxPatchPressure;
  const PatchExtremes fromField = patchExtremes(solver.result());
  EXPECT_NEAR(fromColumns, fromField.maxPressure, 1e-12 * fromField.maxPressure);
  EXPECT_GT(fromColumns, 1.5 * solver.spec().ambientPressure);
  EXPECT_LT(fromColumns, r.maxPressure);  // a mean is below the one-cell peak
  EXPECT_DOUBLE_EQ(solver.result().minPatchFraction, 1.0);
}

}  // namespace
}  // namespace rotorsim::test
