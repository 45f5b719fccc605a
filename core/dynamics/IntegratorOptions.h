#pragma once
// Settings and counters shared by rotorsim's time integrators (Ros2Integrator,
// CvodeIntegrator). Plain data.
#include <vector>

namespace rotorsim {

struct IntegratorOptions {
  // Local error control: a step is accepted when the weighted RMS norm of its error
  // estimate, with weights 1 / (absoluteTolerance_i + relativeTolerance |y_i|), is <= 1.
  double relativeTolerance = 1e-4;
  double absoluteTolerance = 1e-8;           // used for every component ...
  std::vector<double> absoluteTolerances;    // ... unless this has one entry per component
  double initialStep = 0.0;  // 0: chosen from the tolerances and f(t0, y0)
  double maxStep = 0.0;      // 0: no limit
  double minStep = 0.0;      // a step below this is a failure (0: 1e-14 of the time scale)
  long maxSteps = 10'000'000;
  // Rosenbrock-W only: reuse the finite-difference Jacobian for this many accepted steps
  // (W-methods keep their order with any matrix; a rejected step refreshes it).
  int jacobianReuse = 1;
};

struct IntegratorStatistics {
  long steps = 0;             // accepted
  long rejectedSteps = 0;     // error test or failed right-hand side
  long rhsEvaluations = 0;    // calls of OdeSystem::rhs (including Jacobian columns)
  long jacobianEvaluations = 0;
  long failedRhs = 0;         // rhs returned false
  double lastStep = 0.0;
};

}  // namespace rotorsim
