// The run-up Jacobian's film block from the films' adjoint sensitivities (the default,
// film_jacobian = "exact") against central differences of the right-hand side itself, with
// the films converged tightly, on a whirling state of the paper rotor at 1490 Hz (both
// journals far off-centre and moving, the rings too: the oil-whip regime's kind of state).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "core/config/RotorConfig.h"
#include "core/rotor/CraigBamptonReduction.h"
#include "core/runup/RunUpSimulation.h"

namespace rotorsim {
namespace {

// The largest relative difference over the bearing columns between the exact Jacobian and
// central differences of rhs at (t, y), the films stepped over `filmStep` seconds in every
// evaluation when it is > 0 (film_stages = "whole-step": every stage sees the film of the
// attempted step's length), else from the accepted time t = 0 to t.
double worstJacobianColumn(double t, double filmStep) {
  RotorConfig cfg = defaultRotorConfig();
  cfg.runUp.tableTimes = {0.0, 1.0};
  cfg.runUp.tableSpeedsHz = {1490.0, 1490.0};
  cfg.runUp.filmStepTolerance = 1e-11;
  if (filmStep > 0) cfg.runUp.filmStages = "whole-step";
  const RotorModel model = buildModel(cfg);
  std::vector<int> boundary;
  for (const RotorBearingStation& b : model.bearings) {
    boundary.push_back(b.dofX);
    boundary.push_back(b.dofY);
  }
  const ReducedRotor reduced = craigBamptonReduction(model, boundary, cfg.runUp.reductionCutoffHz);
  const RunUpProfile profile = runUpProfile(cfg.runUp, "test");
  RunUpSystem system(model, reduced, profile, cfg.runUp, defaultTemperatureTable());
  const std::vector<double> y0 = system.initialState(0.0);
  const int n = system.dimension(), r = static_cast<int>(reduced.size());

  // A whirling state: each journal 0.6 c_i off its ring, on a forward whirl at 600 Hz; each
  // ring 0.3 c_o off-centre, whirling too.
  std::vector<double> y = y0;
  const double ci = 8.5e-6, co = 30e-6, whirl = 2 * std::numbers::pi * 600.0;
  std::vector<int> columns;
  for (int b = 0; b < system.bearingCount(); ++b) {
    const int o = system.ringOffset(b);
    const double a = 0.9 + 1.7 * b;  // directions differ between the bearings
    y[o] = 0.3 * co * std::cos(a);
    y[o + 1] = 0.3 * co * std::sin(a);
    y[o + 2] = -0.3 * co * whirl * std::sin(a);
    y[o + 3] = 0.3 * co * whirl * std::cos(a);
    const int jx = reduced.boundaryCoordinate[2 * b], jy = reduced.boundaryCoordinate[2 * b + 1];
    y[jx] = y[o] + 0.6 * ci * std::cos(a + 1.0);
    y[jy] = y[o + 1] + 0.6 * ci * std::sin(a + 1.0);
    y[r + jx] = y[o + 2] - 0.6 * ci * whirl * std::sin(a + 1.0);
    y[r + jy] = y[o + 3] + 0.6 * ci * whirl * std::cos(a + 1.0);
    for (int c : {jx, jy, r + jx, r + jy, o, o + 1, o + 2, o + 3, o + 4}) columns.push_back(c);
  }
  if (filmStep > 0) EXPECT_TRUE(system.beginAttempt(filmStep));  // two-phase films have a history
  std::vector<double> f(n), J(static_cast<std::size_t>(n) * n);
  EXPECT_TRUE(system.rhs(t, y, f));
  EXPECT_TRUE(system.jacobian(t, y, f, J));
  const Eigen::Map<const Eigen::MatrixXd> jac(J.data(), n, n);

  double worst = 0.0;
  std::vector<double> fp(n), fm(n), yp = y;
  for (int c : columns) {
    const bool spin = (c >= 2 * r) && ((c - 2 * r) % 6 == 4);
    const bool velocity = (c >= r && c < 2 * r) || (c >= 2 * r && ((c - 2 * r) % 6 == 2 || (c - 2 * r) % 6 == 3));
    const double h = spin ? 1e-6 * std::abs(y[c]) : 1e-6 * ci * (velocity ? whirl : 1.0);
    yp[c] = y[c] + h;
    EXPECT_TRUE(system.rhs(t, yp, fp));
    yp[c] = y[c] - h;
    EXPECT_TRUE(system.rhs(t, yp, fm));
    yp[c] = y[c];
    Eigen::VectorXd fd(n);
    for (int i = 0; i < n; ++i) fd[i] = (fp[i] - fm[i]) / (2 * h);
    worst = std::max(worst, (jac.col(c) - fd).norm() / fd.norm());
  }
  return worst;
}

TEST(RunUpSystem, ExactFilmJacobianMatchesCentralDifferencesOfTheRightHandSide) {
  EXPECT_LT(worstJacobianColumn(2e-6, 0.0), 1e-4);  // one step after the accepted state at t = 0
}

// With film_stages = "whole-step" the step's start is no longer the accepted state: f and the
// Jacobian there are those of the films over the attempted step (5 us), the same films every
// stage of the attempt sees.
TEST(RunUpSystem, WholeStepFilmsJacobianIsThatOfTheAttemptedStep) {
  EXPECT_LT(worstJacobianColumn(0.0, 5e-6), 1e-4);
}

}  // namespace
}  // namespace rotorsim
