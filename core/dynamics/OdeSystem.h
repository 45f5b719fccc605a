#pragma once
// A first-order system y' = f(t, y) as the time integrators see it (docs/model.md#run-up). The rotor
// run-up and the journal benchmark both implement it; the integrator knows nothing of films.
//
// Films carry a history (the lubricant fraction of the last accepted step, README "film
// solver"), so the right-hand side is not a pure function of (t, y): it is the film solved
// by one backward-Euler step from the last ACCEPTED time t_a to t. That is why a system
// gets the onAccepted() hook: the integrator calls it once per accepted step, in order, and
// never for trial states (stages, Jacobian columns, rejected steps).
#include <span>

namespace rotorsim {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  virtual int dimension() const = 0;

  // ydot = f(t, y). Returns false when f cannot be evaluated at this trial state (a film
  // solve did not converge, a gap closed): the integrator then retries with a smaller
  // step, so a recoverable failure must not throw. t >= the last accepted time.
  virtual bool rhs(double t, std::span<const double> y, std::span<double> ydot) = 0;

  // Optional: the Jacobian df/dy at (t, y), n x n, column-major (J[i + n j] = df_i/dy_j),
  // given f = f(t, y) (empty when the integrator has not evaluated it). Return false (the default) to let the integrator difference f.
  // A rotor provides its structural part in closed form and differences only the film
  // forces over the few bearing states, instead of n film solves per Jacobian.
  virtual bool jacobian(double t, std::span<const double> y, std::span<const double> f, std::span<double> J) {
    (void)t, (void)y, (void)f, (void)J;
    return false;
  }

  // Optional: the integrator is about to attempt a step of length h from the last accepted
  // state. A system whose f depends on the attempted step returns true: a run-up whose films
  // are advanced over the whole attempted step in every stage (RunUpSettings::filmStages).
  // The integrator then evaluates f at the step's start anew for each attempt, and takes
  // the Jacobian there after f (where the system has just solved its films).
  virtual bool beginAttempt(double h) {
    (void)h;
    return false;
  }

  // The integrator accepted the step of length dt that ends at (t, y). A system with a
  // history (films) advances it here; the default has none.
  virtual void onAccepted(double t, std::span<const double> y, double dt) {
    (void)t, (void)y, (void)dt;
  }
};

}  // namespace rotorsim
