#include "app/RunNumerics.h"

#include <fmt/format.h>

#include "core/runup/FloatingRingBearing.h"

namespace rotorsim::app {

nlohmann::json runNumericsJson(const RunUpSettings& s, const char* integratorName) {
  nlohmann::json j;
  j["inner_grid"] = fmt::format("{}x{}", s.innerCellsCircumferential, s.innerCellsAxial);
  j["outer_grid"] = fmt::format("{}x{}", s.outerCellsCircumferential, s.outerCellsAxial);
  j["relative_tolerance"] = s.relativeTolerance;
  j["displacement_tolerance_m"] = s.displacementTolerance;
  j["integrator"] = integratorName;
  // The films' lubricant fraction advances with the accepted steps by this scheme, outside
  // the integrator's error estimate (core/film/ReynoldsSolver).
  j["film_time_scheme"] = s.filmTimeScheme;
  j["film_step_tolerance"] = s.filmStepTolerance;
  j["film_jacobian"] = s.filmJacobian;  // "exact" (adjoint sensitivities) or "finite-difference"
  j["film_jacobian_point"] = s.filmJacobianPoint;  // "step" or "accepted"
  j["film_stages"] = s.filmStages;  // "own-time" or "whole-step"
  j["jacobian_reuse"] = s.resolvedJacobianReuse();
  j["reduction_cutoff_Hz"] = s.reductionCutoffHz;
  j["max_film_eccentricity"] = kMaxFilmEccentricity;
  j["centrifugal_hole_pressure"] = s.centrifugalHolePressure;
  j["sample_rate_Hz"] = s.sampleRate;
  // Where the temperatures came from: "table" (over rotor speed) or "network" (transient).
  j["thermal_model"] = s.thermalModel;
  if (s.thermalModel == "network") j["thermal_initial_temperatures"] = s.thermalStart;
  return j;
}

}  // namespace rotorsim::app
