#pragma once
// Finite-volume solver of the mass-conserving Reynolds equation (paper Eq. 2, 13) on the
// unrolled, cell-centred film grid, periodic in phi. One object per film; all buffers are
// allocated at construction, so a solve allocates nothing.
#include <memory>

#include "core/film/FilmKinematics.h"
#include "core/film/FilmResult.h"
#include "core/film/FilmSensitivities.h"
#include "core/film/FilmSpec.h"

namespace rotorsim {

class ReynoldsSolver {
 public:
  explicit ReynoldsSolver(const FilmSpec& spec);
  ~ReynoldsSolver();
  ReynoldsSolver(const ReynoldsSolver&) = delete;
  ReynoldsSolver& operator=(const ReynoldsSolver&) = delete;

  // Steady film for the given positions, velocities and spins: the time term reduces to
  // F * dh/dt (squeeze from the given velocities), as for dynamic coefficients.
  const FilmResult& solveStationary(const FilmKinematics& k);

  // One step of length dt from the stored previous state(s), by the spec's time scheme
  // (backward Euler, or BDF2 over the last two accepted states). Does not change the stored
  // state: call acceptStep() once the caller accepts the step.
  // With the short-bearing closed form the returned fields are filled by result() (loads()).
  const FilmResult& step(const FilmKinematics& k, double dt);
  void acceptStep();

  // d(force on the inner body, torques)/d(kinematics) of the last solve (step or
  // stationary), at that solve's history and step length, from the adjoint of its converged
  // equations: one more factorisation and four substitutions, no film solves. Call before
  // anything changes the history or the oil (acceptStep, resetToFlooded, restoreState,
  // setOperatingConditions, setHolePressure); after that, or after a solve that did not
  // converge, the result is not valid. Allocates nothing.
  const FilmSensitivities& sensitivities();

  // The previous state (lubricant fraction per solver cell) the next step starts from.
  // Set after a stationary solve; saved/restored by the run-up's resume.
  void resetToFlooded();

  // Oil and gap at the current operating point (run-up: viscosity and clearance follow the
  // temperature table, docs/model.md#oil-and-temperatures). Takes effect from the next solve; the history stays.
  void setOperatingConditions(double viscosity, double temperature, double clearance);
  // Pressure at the mouths of the spec's supply holes [Pa, absolute], from the next solve on.
  void setHolePressure(double pressure);

  // Everything a later step depends on (the previous lubricant fraction and Newton's warm
  // start), for a checkpoint: a solver restored from it continues bit for bit.
  int stateSize() const;
  void saveState(double* out) const;
  void restoreState(const double* in);

  // The last solve's result, fields included.
  const FilmResult& result() const;
  // The same without filling what is still pending: its loads, flows and scalars are
  // current, its fields are not for a short-bearing step (the closed form fills them only when
  // result() is asked: the integrator's stages read the loads alone).
  const FilmResult& loads() const;
  const FilmSpec& spec() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotorsim
