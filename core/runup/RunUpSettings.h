#pragma once
// What a run-up does besides the rotor itself: the speed profile, the cavitation model and
// film grids, temperatures and thermal clearances, contact, the integrator and what is
// recorded. Plain data, SI units; read from the config's [runup], [thermal], [contact] and
// [oil] tables (core/config/RotorConfig, README "Run-up config"), defaults as docs/model.md gives.
#include <string>
#include <vector>

#include "core/film/FilmSpec.h"
#include "core/oil/OilProperties.h"
#include "core/runup/ContactLaw.h"
#include "core/thermal/ThermalNetworkSpec.h"

namespace rotorsim {

// The longest simulated time a run-up, its recording and checkpoint intervals may span [s]:
// 11.6 days, far beyond what can be computed, small enough that sample counts fit a long.
inline constexpr double kMaxRunUpDuration = 1e6;

struct RunUpSettings {
  // Speed profile (paper Sect. 3): linear ramp, or a (time, speed) table when one is given.
  double startSpeedHz = 333.0, endSpeedHz = 3000.0;
  double duration = 5.0;                         // [s]
  std::vector<double> tableTimes, tableSpeedsHz;  // [s], [Hz]

  CavitationModel model = CavitationModel::TwoPhase;
  // Film grids. The grid study's 1 %-load grids (inner 128 x 24, outer 64 x 16, README "Grid
  // study") make a full run-up take hours on two cores; the run-up defaults to one level
  // coarser (inner 64 x 16, outer 32 x 8), measured in README "Run-up speed and accuracy".
  int innerCellsCircumferential = 64, innerCellsAxial = 16;
  int outerCellsCircumferential = 32, outerCellsAxial = 8;
  // The inner film's hole mouths at the supply pressure less the centrifugal head of the oil
  // turning with the ring in its radial holes (docs/model.md#full-floating-ring-bearing, an option; see
  // centrifugalHolePressure in RunUpSystem.h).
  bool centrifugalHolePressure = false;
  // The films' storage term in a step: "backward-euler" (first order) or "bdf2" (second
  // order over the last two accepted steps; core/film/FilmSpec.h FilmTimeScheme).
  std::string filmTimeScheme = "backward-euler";
  // The films each stage of a step sees (models with a history: two-phase, Elrod):
  // "own-time", the films advanced from the accepted time to the stage's own time c_i h; or
  // "whole-step", advanced over the whole attempted step h with the stage's kinematics. A
  // cavitated film relaxes towards its rupture and reformation fronts within a few
  // microseconds, so films stepped over the different c_i h of one step disagree by more
  // than the step's error (measured: 1.3 % of the inner film's force between its accepted
  // solve and a 10 ns step from it), and the error test, seeing that, cuts the step to ~1 us.
  // With "whole-step" every stage, and the Jacobian, has the film of one step length
  // (docs/numerics.md#film-stages).
  std::string filmStages = "own-time";
  // Newton tolerance of the films' transient steps (FilmSpec::stepTolerance, scaled residual).
  double filmStepTolerance = 1e-6;

  // The oil of every film (one oil for the machine).
  OilSpec oil;

  // Temperatures over speed (CSV, core/oil/TemperatureTable.h); empty = the built-in
  // estimate assets/temperatures_default.csv.
  std::string temperatureTable;
  double alphaShaft = 11.5e-6, alphaRing = 11.5e-6, alphaHousing = 11.5e-6;  // [1/K]
  double assemblyTemperature = 293.15;  // [K], where Table 3's clearances hold
  // Where the temperatures come from: "table" (the table above, over rotor speed) or
  // "network" (each bearing's transient thermal network, core/thermal, advanced with the
  // accepted steps from the films' friction powers and side flows; docs/thermal.md).
  std::string thermalModel = "table";
  // The network's coefficients and capacities ([thermal]; also `rotorsim thermal`'s).
  ThermalNetworkSpec thermalNetwork;
  // The network's temperatures at the start: "steady" (the steady network at the start
  // speed, films at their static equilibrium) or "supply" (every node at the supply
  // temperature: a cold start).
  std::string thermalStart = "steady";

  // Contact once a film closes (core/runup/ContactLaw.h); the stiffness of each film is the
  // line-contact E* L of its own length unless contactStiffness > 0.
  ContactParameters contact;
  double contactRestitution = 0.5, contactImpactSpeed = 0.05;  // -> Hunt-Crossley alpha
  double contactStiffness = 0.0;                                // [N/m], 0 = from E and L

  // Integrator (core/dynamics): "ros2" (default, measured faster; README) or "cvode".
  std::string integrator = "ros2";
  // ROS2's error estimate is its embedded first-order solution's, so the step falls with
  // the square root of the tolerance; the second-order solution it advances is far more
  // accurate than rtol says. 1e-2 with 10 nm on displacements (0.1 % of c_i): README.
  double relativeTolerance = 1e-2;
  double displacementTolerance = 1e-8;  // absolute, on displacements [m]
  // The films' block of the Jacobian: "exact", from each film's adjoint sensitivities
  // (no film solves; the Jacobian is then fresh every step), or "finite-difference", nine
  // columns of film solves per bearing (the way before; it was reused for 50 steps).
  std::string filmJacobian = "exact";
  // Where the exact film block is taken: "step", the films stepped from t_n to t_n + h at y_n
  // (one film solve per Jacobian), or "accepted", the accepted solve's own sensitivities (no
  // solve; its backward-Euler step is the last step's length, not this one's). A W-method
  // keeps its order with either. Films without history (half-Sommerfeld, short-bearing) always
  // use the accepted solve: for them the two are the same film.
  std::string filmJacobianPoint = "step";
  // ROS2: accepted steps per Jacobian; 0 = 1 with the exact film Jacobian, 50 with finite
  // differences (a Jacobian reused across steps of other lengths is a poor W-matrix:
  // README "Run-up speed and accuracy").
  int jacobianReuse = 0;
  int resolvedJacobianReuse() const { return jacobianReuse > 0 ? jacobianReuse : (filmJacobian == "exact" ? 1 : 50); }
  // Shaft reduction (core/rotor/CraigBamptonReduction.h): interior modes kept below this,
  // twice the paper's top speed (the fixed-interface modes of the paper rotor are at
  // 1070, 3648, 4665, 5744, 15557 Hz).
  double reductionCutoffHz = 6000.0;

  // Threads for the bearings' film solves (results are the same bits with any count:
  // core/runup/ParallelFor.h); 0 = automatic, resolvedFilmThreads(). The command line's
  // --threads overrides it.
  int filmThreads = 0;
  // The automatic count follows the films' cost (docs/numerics.md#film-threads): a second
  // thread pays only when one bearing's films cost more than handing them to a worker and
  // waiting for it (tests/bench/bench_film_threads: the crossover is a task of ~27 us CPU).
  // The short-bearing closed form costs ~3 us per bearing (both films), a Reynolds model's
  // Newton solves 90-220 us (bench_film): one thread for the first, two (one per bearing)
  // otherwise.
  int resolvedFilmThreads() const {
    return filmThreads > 0 ? filmThreads : (model == CavitationModel::ShortBearing ? 1 : 2);
  }

  // Recording (run.h5): time series rate, field snapshot interval, checkpoint interval.
  double sampleRate = 10000.0;       // [Hz]: Nyquist 5 kHz > 1.25 x 3000 Hz
  double fieldInterval = 0.025;      // [s]
  double checkpointInterval = 0.05;  // [s]
};

}  // namespace rotorsim
