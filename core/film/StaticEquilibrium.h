#pragma once
// The eccentricity at which a film carries a given static load: the inner body's centre e
// such that the film force on it balances the load, F(e) + W = 0. Damped Newton in the
// plane with a finite-difference Jacobian of the film force, e kept inside the clearance.
#include "core/film/ReynoldsSolver.h"

namespace rotorsim {

struct StaticEquilibrium {
  Vec2 eccentricity;  // inner minus outer centre [m]
  int iterations = 0;
  bool converged = false;
  double relativeForceError = 0.0;  // |F + W| / |W| at the end
};

// `k` gives the spins and the outer body's position; its inner position is the start and is
// replaced by the result. The solver's last result is the film at equilibrium.
StaticEquilibrium findStaticEquilibrium(ReynoldsSolver& solver, FilmKinematics k, Vec2 load,
                                        double tolerance = 1e-9, int maxIterations = 60);

}  // namespace rotorsim
