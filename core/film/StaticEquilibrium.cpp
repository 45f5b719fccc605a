#include "core/film/StaticEquilibrium.h"

#include <cmath>

namespace rotorsim {

namespace {
Vec2 netForce(ReynoldsSolver& s, FilmKinematics& k, Vec2 e, Vec2 load) {
  k.innerPosition = {k.outerPosition.x + e.x, k.outerPosition.y + e.y};
  const FilmResult& r = s.solveStationary(k);
  return {r.forceOnInner.x + load.x, r.forceOnInner.y + load.y};
}
}  // namespace

StaticEquilibrium findStaticEquilibrium(ReynoldsSolver& solver, FilmKinematics k, Vec2 load,
                                        double tolerance, int maxIterations) {
  const double c = solver.spec().clearance;
  const double W = std::hypot(load.x, load.y);
  StaticEquilibrium out;
  Vec2 e{k.innerPosition.x - k.outerPosition.x, k.innerPosition.y - k.outerPosition.y};
  if (std::hypot(e.x, e.y) < 1e-3 * c) {
    // Start at eps = 0.3 along the load (the journal sinks towards the load; the film then
    // turns it by the attitude angle).
    e = {0.3 * c * load.x / W, 0.3 * c * load.y / W};
  }
  Vec2 f = netForce(solver, k, e, load);
  for (int it = 1; it <= maxIterations; ++it) {
    out.iterations = it;
    const double h = 1e-6 * c;
    const Vec2 fx = netForce(solver, k, {e.x + h, e.y}, load);
    const Vec2 fy = netForce(solver, k, {e.x, e.y + h}, load);
    const double a = (fx.x - f.x) / h, b = (fy.x - f.x) / h;
    const double cc = (fx.y - f.y) / h, d = (fy.y - f.y) / h;
    const double det = a * d - b * cc;
    if (!std::isfinite(det) || det == 0.0) break;
    Vec2 step{-(d * f.x - b * f.y) / det, -(-cc * f.x + a * f.y) / det};
    // Damping: stay inside the clearance and take at most 0.2 c per iteration.
    double len = std::hypot(step.x, step.y);
    if (len > 0.2 * c) step = {step.x * 0.2 * c / len, step.y * 0.2 * c / len};
    double lambda = 1.0;
    Vec2 next{};
    Vec2 fNext{};
    for (int ls = 0; ls < 12; ++ls) {
      next = {e.x + lambda * step.x, e.y + lambda * step.y};
      const double r = std::hypot(next.x, next.y);
      if (r > 0.995 * c) {
        lambda *= 0.5;
        continue;
      }
      fNext = netForce(solver, k, next, load);
      if (std::hypot(fNext.x, fNext.y) < std::hypot(f.x, f.y) || ls == 11) break;
      lambda *= 0.5;
    }
    e = next;
    f = fNext;
    out.relativeForceError = std::hypot(f.x, f.y) / W;
    if (out.relativeForceError < tolerance) {
      out.converged = true;
      break;
    }
  }
  netForce(solver, k, e, load);  // leave the solver's result at the equilibrium
  out.eccentricity = e;
  return out;
}

}  // namespace rotorsim
