#pragma once
// The run-up as a first-order system (docs/model.md#run-up, paper Eq. 1 and Fig. 3): the reduced
// elastic shaft (core/rotor/CraigBamptonReduction.h) at the prescribed speed Omega(t), and at
// each floating-ring station a ring with translation and spin, both films solved in every
// evaluation from their last accepted state (core/runup/FloatingRingBearing.h), plus the
// contact law when a film closes (core/runup/ContactLaw.h).
//
// State y (all SI):
//   eta [r], eta' [r]                     shaft coordinates (boundary = journal x, y first)
//   per ring: x, y, x', y', omega, angle  ring centre, its velocity, spin [rad/s], angle [rad]
//
//   M_r eta'' + (C_r + Omega G_r) eta' + K_r eta = T^t (f_gravity + f_unbalance + f_films + f_contact)
//   m_R r_R'' = F_inner->ring + F_outer->ring + m_R g + contact;  J_R omega' = M_inner + M_outer + contact
//
// Temperatures, viscosities and clearances follow the rotor speed through the temperature
// table (docs/model.md#oil-and-temperatures), or, with the thermal model "network", each
// bearing's transient thermal network (core/thermal/BearingThermalNetwork.h, docs/thermal.md):
// one backward-Euler step per accepted step, heated by the films' friction powers (torque x
// speed of both surfaces) and cooled by their side flows at that step. Either way they are
// updated at every accepted step, after the films' accepted solve.
//
// An evaluation solves the films at one of four stages, each with its own result per
// bearing: a trial state of the integrator (rhs), the Jacobian's base point and its
// perturbed columns, and the accepted state (re-solved once per step: it becomes the films'
// history and what the recorder reads). The force terms stay apart until the equations of
// motion sum them (core/runup/BearingEvaluation.h).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/dynamics/OdeSystem.h"
#include "core/oil/OperatingPoint.h"
#include "core/rotor/BearingStation.h"
#include "core/rotor/CraigBamptonReduction.h"
#include "core/rotor/RotorModel.h"
#include "core/runup/BearingEvaluation.h"
#include "core/runup/ContactLaw.h"
#include "core/runup/FloatingRingBearing.h"
#include "core/runup/ParallelFor.h"
#include "core/runup/RunUpProfile.h"
#include "core/runup/RunUpSettings.h"
#include "core/runup/RunUpSystemState.h"
#include "core/thermal/BearingThermalNetwork.h"

namespace rotorsim {

// Pressure at the inner end of a radial hole through a ring turning at w [rad/s], fed at
// supplyPressure [Pa, absolute] at the outer radius Ro and opening at the bore radius Ri:
// Bernoulli in the rotating frame with the through-flow's dynamic head neglected (the hole
// flow is slow), p(r) - rho w^2 r^2 / 2 = const, so p_i = p_s - rho w^2 (Ro^2 - Ri^2) / 2.
// Not below ambientPressure: a hole cannot pull the film below ambient, it runs part-empty.
double centrifugalHolePressure(double supplyPressure, double ambientPressure, double density, double spin,
                               double outerRadius, double innerRadius);

class RunUpSystem : public OdeSystem {
 public:
  // The model's floating-ring stations become bearings; rigid and linear supports are in
  // the model's matrices. Throws InputError if the table does not cover the profile.
  RunUpSystem(const RotorModel& model, const ReducedRotor& reduced, const RunUpProfile& profile,
              const RunUpSettings& settings, const TemperatureTable& table, ParallelFor* parallel = nullptr);

  int dimension() const override { return dimension_; }
  bool rhs(double t, std::span<const double> y, std::span<double> ydot) override;
  bool beginAttempt(double h) override;
  bool jacobian(double t, std::span<const double> y, std::span<const double> f, std::span<double> J) override;
  void onAccepted(double t, std::span<const double> y, double dt) override;

  // The initial state at t0 (docs/model.md#run-up): static equilibrium of shaft and rings at the
  // start speed (films of the run's own model and grids), ring speeds from the torque
  // balance, films stationary; sets the films' history.
  std::vector<double> initialState(double t0);
  // Films stationary at a given state y0 instead, as the accepted state at t0 (operating
  // conditions of t0).
  void restartAt(double t0, std::span<const double> y0);

  // Checkpoint of everything the continuation reads besides (t, y): films' histories,
  // the accepted evaluation, counters (core/runup/RunUpSystemState.h, flattened).
  // restore() expects the same configuration.
  RunUpSystemState state() const;
  std::vector<double> saveState() const { return state().flatten(); }
  void restoreState(double t, std::span<const double> y, std::span<const double> state);

  // --- what the recorder reads after an accepted step -----------------------------------
  int bearingCount() const { return static_cast<int>(bearings_.size()); }
  int filmCount() const { return 2 * bearingCount(); }  // inner, outer per bearing
  const FloatingRingBearing& bearing(int i) const { return *bearings_[i].films; }
  const std::string& bearingName(int i) const { return bearings_[i].station.name(); }
  const FilmChannels& film(int f) const { return bearings_[f / 2].accepted.film[f % 2]; }
  // The force terms of bearing i at the accepted state. After a restore, until the next
  // accepted step, they are rebuilt from the checkpoint's sums and film channels: the films'
  // and the weight exactly, a contact's as the remainder (to rounding; zero without contact).
  const BearingForces& forces(int i) const { return bearings_[i].accepted.forces; }
  // The shaft's force terms in reduced coordinates: gravity T^t f_g, and the unbalance
  // T^t f_u at the accepted time (into q, sized to the reduced size).
  const Eigen::VectorXd& reducedGravity() const { return gravity_; }
  void reducedUnbalance(Eigen::VectorXd& q) const;
  const FilmResult& filmResult(int f) const;  // fields of the last accepted solve
  // Physical shaft DOF q = T eta, and the ring states of y.
  void shaftDisplacements(std::span<const double> y, Eigen::VectorXd& q) const;
  // The shaft's velocities in every DOF from the state's velocity half.
  void shaftVelocities(std::span<const double> y, Eigen::VectorXd& v) const;
  int ringOffset(int i) const { return 2 * reducedSize_ + 6 * i; }
  const RunUpProfile& profile() const { return profile_; }
  const BearingOperatingPoint& operatingPoint(int i) const { return bearings_[i].conditions; }
  // With the thermal model "network": bearing i's network, its node capacities.
  bool thermalNetwork() const { return settings_.thermalModel == "network"; }
  const BearingThermalNetwork& network(int i) const { return *bearings_[i].network; }
  const ThermalCapacities& capacities(int i) const { return bearings_[i].capacities; }

  // Counters: film solves (each film counts once), Newton iterations, contact onsets.
  long filmSolves() const { return filmSolves_; }
  // Newton iterations of the film solves counted by filmSolves() since this system was made
  // or restored (not in checkpoints: a resumed run counts from its resume point).
  long newtonIterations() const;
  long contactOnsets() const { return contactOnsets_; }
  // The films' last solves are no longer those of the accepted state, as after a restore:
  // called at checkpoint instants, so that a resumed run takes the same Jacobians.
  void forgetFilmSolves() { filmsAtAccepted_ = false; }
  long nonConvergedAccepted() const { return nonConverged_; }

  // Per-component absolute tolerances for the integrator: displacements, velocities (at the
  // whirl frequency scale), ring spin, ring angle (it only places the holes).
  std::vector<double> absoluteTolerances(double displacementTolerance) const;

 private:
  // Where an evaluation's result goes (see the header comment).
  enum class Stage { Trial, JacobianBase, JacobianColumn, Accepted };
  // Sensitivities: no solve, the films' derivatives at their last solves (exact Jacobian).
  enum class FilmSolve { Step, InnerOnly, Stationary, Sensitivities };
  struct Bearing {
    explicit Bearing(const RotorBearingStation& st) : station(st) {}
    BearingStation station;
    int stationIndex = -1;             // into the model's bearings
    int journalX = -1, journalY = -1;  // eta coordinates of the journal
    ClearanceSpec thermal;
    ContactParameters innerContact, outerContact;
    std::unique_ptr<FloatingRingBearing> films;
    BearingOperatingPoint conditions;
    BearingEvaluation trial, jacobianBase, jacobianColumn, accepted;
    FloatingRingSensitivities sensitivities;  // of the films' last solves
    // The thermal network (model "network"; null with the table) and its state: the five
    // node temperatures after the last accepted step [K].
    std::unique_ptr<BearingThermalNetwork> network;
    ThermalCapacities capacities;
    BearingTemperatures temperatures;

    BearingEvaluation& at(Stage s);
    const BearingEvaluation& at(Stage s) const;
    long newtonIterations = 0;  // of this bearing's film solves
  };

  void motions(int b, double t, std::span<const double> y, BodyMotion& journal, BodyMotion& ring) const;
  bool evaluateBearing(int b, double t, std::span<const double> y, double dt, FilmSolve how, BearingEvaluation& out);
  // Contact terms of bearing b at these motions, on the true geometry.
  void contactTerms(const Bearing& br, const BodyMotion& journal, const BodyMotion& ring, ContactLoad& inner,
                    ContactLoad& outer) const;
  bool jacobianFromAcceptedSolve() const;
  // Two-phase and Elrod films carry a lubricant-fraction history; half-Sommerfeld and the
  // short-bearing closed form are functions of the state alone.
  bool filmsHaveHistory() const;
  bool exactFilmJacobian(double t, std::span<const double> y, double dt, Eigen::Map<Eigen::MatrixXd>& jac);
  bool finiteDifferenceFilmJacobian(double t, std::span<const double> y, double dt, Eigen::Map<Eigen::MatrixXd>& jac);
  void updateConditions(double t, std::span<const double> y);
  // The networks one backward-Euler step over dt, from the accepted films at (t, y).
  void advanceTemperatures(double t, std::span<const double> y, double dt);
  BearingTemperatures startTemperatures(const RotorBearingStation& station, double startHz) const;
  void assemble(Stage stage, double t, std::span<const double> y, std::span<double> ydot) const;
  // Solves every bearing's films at (t, y) into its result for `stage`; false if a film
  // is unusable. At the accepted stage a step becomes the films' history.
  bool solveBearings(Stage stage, FilmSolve how, double t, std::span<const double> y, double dt);
  void restoreForceTerms(Bearing& b);

  const RotorModel& model_;
  const ReducedRotor& reduced_;
  RunUpProfile profile_;
  RunUpSettings settings_;
  OilModel oil_;
  TemperatureTable table_;
  ParallelFor serial_;
  ParallelFor* parallel_;
  int reducedSize_ = 0, dimension_ = 0;
  Eigen::MatrixXd minv_, minvK_, minvC_, minvG_;  // M_r^-1 and M_r^-1 (K, C, G)_r
  Eigen::VectorXd gravity_;                      // T^t f_g
  std::vector<Bearing> bearings_;
  // Work, sized at construction: full-model unbalance force, its reduced form, the reduced
  // force and acceleration; a state with one component moved per bearing and the moved
  // components and their increments (Jacobian); contact flags before an accepted step.
  mutable Eigen::VectorXd fullForce_, unbalance_, reducedForce_, acceleration_, gyroscopicWork_;
  std::vector<double> perturbed_;
  // The state of the films' last trial solves (rhs), so that a Jacobian there reuses them.
  std::vector<double> trialState_;
  double trialTime_ = 0.0, trialStep_ = 0.0;  // and the film step length of that solve
  // The attempted step while every stage's films are advanced over the whole step
  // (settings_.filmStages == "whole-step"), 0 otherwise and between attempts.
  double attemptStep_ = 0.0;
  bool trialCurrent_ = false;
  bool filmsAtAccepted_ = false;  // every film's last solve is that of the accepted state
  std::vector<int> columnIndex_;
  std::vector<double> columnStep_;
  std::vector<char> contactBefore_;
  double acceptedTime_ = 0.0;
  std::vector<double> acceptedState_;
  long filmSolves_ = 0, contactOnsets_ = 0, nonConverged_ = 0;

  // The per-bearing job handed to ParallelFor.
  struct Job {
    RunUpSystem* self = nullptr;
    double t = 0.0, dt = 0.0;
    std::span<const double> y;
    Stage stage = Stage::Trial;
    FilmSolve how = FilmSolve::Step;
    std::vector<char> ok;  // per bearing, sized at construction
  } job_;
  static void runJob(void* context, int b);
};

}  // namespace rotorsim
