// Mass-conserving models against a published finite-bearing table: Raimondi & Boyd,
// "A solution for the finite journal bearing and its application to analysis and design",
// ASLE Trans. 1 (1958) 159-209, full (360°) bearing, L/D = 1, film starting at the maximum
// gap (Reynolds / Swift-Stieber condition at rupture). Here the film starts at an axial
// groove at ambient pressure at the maximum gap, where a mass-conserving film re-forms;
// the rupture boundary then comes out of the models themselves.
//   eps   S        attitude [deg]
//   0.2   0.631    74.02
//   0.4   0.264    63.10
//   0.6   0.121    50.58
//   0.8   0.0446   36.24
#include <gtest/gtest.h>

#include "tests/core/film/FilmTestSupport.h"

namespace rotorsim::test {
namespace {

struct TableRow {
  double eps, sommerfeld, attitudeDeg;
};
constexpr TableRow kRaimondiBoydLD1[] = {{0.2, 0.631, 74.02}, {0.4, 0.264, 63.10}, {0.6, 0.121, 50.58}, {0.8, 0.0446, 36.24}};

void checkAgainstTable(CavitationModel model, double speedHz) {
  const double D = 0.05, L = 0.05, c = 50e-6, eta = 0.02;
  FilmSpec spec = plainBearing(model, D, L, c, eta, 128, 32);
  AxialGroove groove;
  groove.angle = std::numbers::pi;  // maximum gap: the journal is displaced along +x
  groove.pressure = spec.ambientPressure;
  spec.supply.axialGrooves.push_back(groove);
  ReynoldsSolver solver(spec);
  for (const TableRow& row : kRaimondiBoydLD1) {
    const FilmResult& r = solver.solveStationary(journalAt(row.eps, c, 2 * std::numbers::pi * speedHz));
    ASSERT_TRUE(r.converged);
    const RadialTangential f = loadComponents(r);
    const double W = std::hypot(f.radial, f.tangential);
    const double S = std::pow(0.5 * D / c, 2) * eta * speedHz * L * D / W;
    EXPECT_NEAR(S / row.sommerfeld, 1.0, 0.025) << "eps = " << row.eps;
    EXPECT_NEAR(std::atan2(f.tangential, f.radial) * 180 / std::numbers::pi, row.attitudeDeg, 1.0)
        << "eps = " << row.eps;
  }
}

TEST(RaimondiBoydTable, ElrodFullBearingLOverDOne) { checkAgainstTable(CavitationModel::Elrod, 50.0); }

TEST(RaimondiBoydTable, TwoPhaseFullBearingLOverDOneAtHighLoad) {
  // The two-phase model lets the cavity pressure fall below ambient (about 0.03-0.1 MPa
  // absolute); at 1000 Hz the film pressures are 15-350 MPa, so that sub-ambient part is
  // below 1 % of the load and the model must reproduce the constant-cavity-pressure table.
  checkAgainstTable(CavitationModel::TwoPhase, 1000.0);
}

}  // namespace
}  // namespace rotorsim::test
