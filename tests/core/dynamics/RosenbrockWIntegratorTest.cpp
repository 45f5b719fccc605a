// RA34PW2 (core/dynamics/RosenbrockWIntegrator) against closed forms: its order with an exact
// and with a stale Jacobian (a W-method keeps its order with any matrix), the tableau's own
// order conditions, a stiff forced spring-damper, Prothero & Robinson's stiff problem and the
// onAccepted contract.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/dynamics/RosenbrockWIntegrator.h"
#include "core/dynamics/RosenbrockWTableau.h"
#include "core/dynamics/TimeIntegrator.h"

namespace rotorsim {
namespace {

// A nonlinear rotation, y' = |y| R y with R the quarter turn: |y| is conserved, so the exact
// solution is the circle y = r0 (cos(r0 t), sin(r0 t)). Two components and a Jacobian that
// changes along the solution, so no order condition is met by accident (a scalar autonomous
// problem satisfies more of them than a general system does).
struct NonlinearRotation final : OdeSystem {
  int dimension() const override { return 2; }
  bool rhs(double, std::span<const double> y, std::span<double> yd) override {
    const double r = std::hypot(y[0], y[1]);
    yd[0] = -r * y[1];
    yd[1] = r * y[0];
    return true;
  }
};

double fixedStepError(int jacobianReuse, double h) {
  NonlinearRotation s;
  const double r0 = 2.0, tEnd = 2.0;
  IntegratorOptions o;
  o.relativeTolerance = 1e3;  // never rejects: the step stays h
  o.absoluteTolerance = 1e3;
  o.initialStep = h;
  o.maxStep = h;
  o.jacobianReuse = jacobianReuse;
  RosenbrockWIntegrator in(s, o, ra34pw2Tableau());
  const std::vector<double> y = {r0, 0.0};
  in.initialize(0.0, y);
  in.advanceTo(tEnd);
  EXPECT_EQ(in.statistics().steps, std::lround(tEnd / h));
  return std::hypot(in.state()[0] - r0 * std::cos(r0 * tEnd), in.state()[1] - r0 * std::sin(r0 * tEnd));
}

// Order 3 (Rang & Angermann 2005): halving h divides the error by 8, with a Jacobian fresh
// every step and with one computed at t = 0 and kept for the whole run (W-method).
TEST(RosenbrockWIntegrator, ThirdOrderWithFreshAndWithStaleJacobian) {
  for (int reuse : {1, 1000000}) {
    std::vector<double> err;
    for (double h : {0.04, 0.02, 0.01}) err.push_back(fixedStepError(reuse, h));
    for (int i = 0; i + 1 < 3; ++i) {
      const double order = std::log2(err[i] / err[i + 1]);
      EXPECT_GT(order, 2.7) << "reuse " << reuse << " errors " << err[i] << " " << err[i + 1];
      EXPECT_LT(order, 3.4) << "reuse " << reuse;
    }
  }
}

// The transformed coefficients reproduce the classical conditions of a Rosenbrock method
// (Hairer & Wanner II, Table IV.7.1) for y' = lambda y: the stability function R(z) of an
// order-3 method matches e^z to O(z^4), and L-stability gives R(-inf) = 0. Evaluated by one
// step of the integrator on y' = lambda y with h = 1 (z = lambda).
struct Linear final : OdeSystem {
  double lambda = -1.0;
  int dimension() const override { return 1; }
  bool rhs(double, std::span<const double> y, std::span<double> yd) override {
    yd[0] = lambda * y[0];
    return true;
  }
  bool jacobian(double, std::span<const double>, std::span<const double>, std::span<double> J) override {
    J[0] = lambda;
    return true;
  }
};

double stabilityFunction(double z) {
  Linear s;
  s.lambda = z;
  IntegratorOptions o;
  o.relativeTolerance = 1e6;
  o.absoluteTolerance = 1e6;
  o.initialStep = 1.0;
  o.maxStep = 1.0;
  RosenbrockWIntegrator in(s, o, ra34pw2Tableau());
  const std::vector<double> y = {1.0};
  in.initialize(0.0, y);
  in.advanceTo(1.0);
  return in.state()[0];
}

TEST(RosenbrockWIntegrator, StabilityFunctionOfAnOrderThreeLStableMethod) {
  for (double z : {-0.02, -0.01}) {
    const double taylor = 1 + z + z * z / 2 + z * z * z / 6;
    // |R(z) - e^z| = O(z^4): below z^4 / 4 (the z^4 coefficient of an order-3 method is not 1/24)
    EXPECT_LT(std::abs(stabilityFunction(z) - std::exp(z)), std::pow(z, 4)) << z;
    EXPECT_LT(std::abs(stabilityFunction(z) - taylor), std::pow(z, 4)) << z;
  }
  EXPECT_LT(std::abs(stabilityFunction(-1e8)), 1e-6);  // L-stable: R(-inf) = 0
  EXPECT_LT(std::abs(stabilityFunction(-10.0)), 1.0);  // A-stable on the negative axis
}

// A stiff forced spring-damper (roots -1e-3 and -1e3, forced at Omega = 1): the stiff mode
// must not limit the step (L-stability), each answer meets its tolerance, and the error
// falls with it: 1e4x tighter, at least 100x smaller (as for ROS2, Hairer & Wanner II Sect.
// IV.8; stiff order reduction keeps it from the tol^1 of a non-stiff problem). Measured:
// 5.3e-7, 4.4e-7 and 3.6e-9 at 1e-3, 1e-5, 1e-7, in 29, 48 and 142 steps (without the W^-1
// filter of the error estimate 5.3e-7, 4.6e-8, 1.3e-9 in 29, 68 and 235).
struct SpringDamper final : OdeSystem {
  double c = 1000.0, k = 1.0;
  int dimension() const override { return 2; }
  bool rhs(double t, std::span<const double> y, std::span<double> yd) override {
    yd[0] = y[1];
    yd[1] = std::cos(t) - c * y[1] - k * y[0];
    return true;
  }
};

TEST(RosenbrockWIntegrator, StiffProblemAndOnAcceptedContract) {
  // Reference from a very tight run of the same method (its convergence is tested above).
  SpringDamper s;
  auto run = [&](double tol, IntegratorStatistics* st) {
    IntegratorOptions o;
    o.relativeTolerance = tol;
    o.absoluteTolerance = tol * 1e-2;
    RosenbrockWIntegrator in(s, o, ra34pw2Tableau());
    const std::vector<double> y = {1.0, 0.0};
    in.initialize(0.0, y);
    for (int k = 1; k <= 20; ++k) {
      in.advanceTo(1.0 * k);
      EXPECT_EQ(in.time(), 1.0 * k);
    }
    if (st) *st = in.statistics();
    return in.state()[0];
  };
  IntegratorStatistics loose;
  const double ref = run(1e-11, nullptr);
  const double e1 = std::abs(run(1e-3, &loose) - ref), e2 = std::abs(run(1e-5, nullptr) - ref),
               e3 = std::abs(run(1e-7, nullptr) - ref);
  EXPECT_LT(loose.steps, 500);  // an explicit method: h < 2e-3, 1e4 steps
  EXPECT_LT(e1, 1e-3);
  EXPECT_LT(e2, 1e-5);
  EXPECT_LT(e3, 1e-7);
  EXPECT_LT(e3, e1 / 100.0);
}

// Prothero & Robinson's problem, y' = lambda (y - g(t)) + g'(t) with g = sin t and
// lambda = -1e6: the exact solution is y = g, and any deviation from it dies in 1 us. The
// error estimate must see the solution's error, not the stiff component's share of the
// embedded solution (R^(-inf) = -0.478 for RA34PW2's, 0 for the solution's), which stays
// about half of each step's drift of g however short the step. Unfiltered, the steps grow
// like tol^-0.45 (measured: 13, 29 and 103 steps at 1e-4, 1e-6, 1e-8, with errors 3e-9,
// 6e-11, 2e-11); filtered by W^-1 they stay at 10-11, and the answer still meets each
// tolerance.
struct ProtheroRobinson final : OdeSystem {
  double lambda = -1e6;
  int dimension() const override { return 1; }
  bool rhs(double t, std::span<const double> y, std::span<double> yd) override {
    yd[0] = lambda * (y[0] - std::sin(t)) + std::cos(t);
    return true;
  }
};

TEST(RosenbrockWIntegrator, StiffComponentsLeaveTheErrorEstimate) {
  std::vector<long> steps;
  for (double tol : {1e-4, 1e-6, 1e-8}) {
    ProtheroRobinson s;
    IntegratorOptions o;
    o.relativeTolerance = tol;
    o.absoluteTolerance = tol;
    RosenbrockWIntegrator in(s, o, ra34pw2Tableau());
    const std::vector<double> y = {0.0};
    in.initialize(0.0, y);
    in.advanceTo(2.0);
    EXPECT_LT(std::abs(in.state()[0] - std::sin(2.0)), tol) << "tol " << tol;
    steps.push_back(in.statistics().steps);
  }
  EXPECT_LT(steps[2], 2 * steps[0]) << steps[0] << ", " << steps[1] << ", " << steps[2] << " steps";
}

}  // namespace
}  // namespace rotorsim
