#pragma once
// Ocvirk's short-bearing solution (L/D -> 0: the circumferential Poiseuille flow is
// neglected) with the half-Sommerfeld condition, in closed form for any kinematics:
//   d/dz( h^3/(12 eta) dp/dz ) = U_m dh/dx + dh/dt  =: G(phi)
//   p - p_amb = 6 eta G / h^3 * (z^2 - L^2/4),   set to 0 where negative.
// Ocvirk & DuBois, NACA TN 2808 (1952); the steady closed forms are in docs/model.md#closed-forms-the-tests-use.
#include "core/film/FilmGrid.h"
#include "core/film/FilmKinematics.h"
#include "core/film/FilmResult.h"
#include "core/film/FilmSensitivities.h"
#include "core/film/FilmSpec.h"

namespace rotorsim {

// Loads and fields: shortBearingLoads, then shortBearingFields.
void solveShortBearing(const FilmSpec& spec, const FilmGrid& grid, const FilmKinematics& k,
                       FilmResult& result);
// The force, torques, flows and the scalars (min gap, max pressure) alone: a sum over the
// grid's columns. The integrator's stages need only these, and the fields' N_phi x N_z cells
// cost several times the sums.
void shortBearingLoads(const FilmSpec& spec, const FilmGrid& grid, const FilmKinematics& k,
                       FilmResult& result);
// The fields of that solution per cell (pressure, gap; fraction 1 and no supply cells), for
// the spec's geometry at this viscosity [Pa s] and clearance [m] (those of the loads' solve).
void shortBearingFields(const FilmSpec& spec, double viscosity, double clearance, const FilmGrid& grid,
                        const FilmKinematics& k, FilmResult& result);

// The derivatives of that closed form's force and torques (the same column sums,
// differentiated exactly; the pressure's clipping at G = 0 is continuous, its slope there
// taken from the clipped side).
void shortBearingSensitivities(const FilmSpec& spec, const FilmGrid& grid, const FilmKinematics& k,
                               FilmSensitivities& out);

}  // namespace rotorsim
