#include "core/runup/FloatingRingBearing.h"

#include <cmath>
#include <stdexcept>

namespace rotorsim {

namespace {
// The inner body's centre moved towards the outer's so that |e| <= kMaxFilmEccentricity c.
Vec2 limitedPosition(Vec2 inner, Vec2 outer, double clearance) {
  const double ex = inner.x - outer.x, ey = inner.y - outer.y;
  const double r = std::hypot(ex, ey), rMax = kMaxFilmEccentricity * clearance;
  if (r <= rMax) return inner;
  return {outer.x + ex * rMax / r, outer.y + ey * rMax / r};
}

// d(limitedPosition)/d(inner) (row-major 2x2); d/d(outer) is I minus this. Beyond the limit
// the inner centre sits at outer + rMax e/|e|: only e's direction moves it.
void limitedPositionSlope(Vec2 inner, Vec2 outer, double clearance, double out[2][2]) {
  const double ex = inner.x - outer.x, ey = inner.y - outer.y;
  const double r = std::hypot(ex, ey), rMax = kMaxFilmEccentricity * clearance;
  if (r <= rMax) {
    out[0][0] = out[1][1] = 1.0;
    out[0][1] = out[1][0] = 0.0;
    return;
  }
  const double ux = ex / r, uy = ey / r, f = rMax / r;
  out[0][0] = f * (1.0 - ux * ux);
  out[1][1] = f * (1.0 - uy * uy);
  out[0][1] = out[1][0] = -f * ux * uy;
}
}  // namespace

FloatingRingBearing::FloatingRingBearing(const FilmSpec& innerFilm, const FilmSpec& outerFilm,
                                         double ringMass, double ringPolarInertia, Vec2 gravity)
    : inner_(innerFilm), outer_(outerFilm), ringMass_(ringMass), ringInertia_(ringPolarInertia), gravity_(gravity) {
  if (!(ringMass > 0.0) || !(ringPolarInertia > 0.0))
    throw std::invalid_argument("floating ring: mass and polar inertia must be > 0");
}

// Inner film: the journal is the inner body, the ring bore the outer one; the connecting
// holes turn with the ring (FilmSpec of the inner film has them on the outer body).
FilmKinematics FloatingRingBearing::innerKinematics(const BodyMotion& journal, const BodyMotion& ring) const {
  FilmKinematics k;
  k.innerPosition = limitedPosition(journal.position, ring.position, inner_.spec().clearance);
  k.innerVelocity = journal.velocity;
  k.innerSpin = journal.spin;
  k.innerAngle = journal.angle;
  k.outerPosition = ring.position;
  k.outerVelocity = ring.velocity;
  k.outerSpin = ring.spin;
  k.outerAngle = ring.angle;
  return k;
}

// Outer film: the ring's outer surface inside the still housing.
FilmKinematics FloatingRingBearing::outerKinematics(const BodyMotion& ring) const {
  FilmKinematics k;
  k.innerPosition = limitedPosition(ring.position, {0.0, 0.0}, outer_.spec().clearance);
  k.innerVelocity = ring.velocity;
  k.innerSpin = ring.spin;
  k.innerAngle = ring.angle;
  return k;
}

const FloatingRingLoads& FloatingRingBearing::solveStationary(const BodyMotion& journal, const BodyMotion& ring) {
  inner_.solveStationary(innerKinematics(journal, ring));
  outer_.solveStationary(outerKinematics(ring));
  return collect();
}

const FloatingRingLoads& FloatingRingBearing::step(const BodyMotion& journal, const BodyMotion& ring, double dt) {
  inner_.step(innerKinematics(journal, ring), dt);
  outer_.step(outerKinematics(ring), dt);
  return collect();
}

const FloatingRingLoads& FloatingRingBearing::stepInnerFilm(const BodyMotion& journal, const BodyMotion& ring,
                                                           double dt) {
  inner_.step(innerKinematics(journal, ring), dt);
  return collect();
}

const FloatingRingSensitivities& FloatingRingBearing::sensitivities(const BodyMotion& journal,
                                                                   const BodyMotion& ring) {
  FloatingRingSensitivities& s = sensitivities_;
  s = {};
  const FilmSensitivities& a = inner_.sensitivities();
  const FilmSensitivities& b = outer_.sensitivities();
  if (!a.valid || !b.valid) return s;
  using I = FilmInput;
  auto at = [](const FilmSensitivities& f, FilmOutput o, I i) { return f(o, i); };
  double li[2][2], lo[2][2];
  limitedPositionSlope(journal.position, ring.position, inner_.spec().clearance, li);
  limitedPositionSlope(ring.position, {0.0, 0.0}, outer_.spec().clearance, lo);
  // Per film output: its derivatives with respect to the nine body states.
  auto innerFilm = [&](FilmOutput o, double* col) {
    const double dx = at(a, o, I::InnerX), dy = at(a, o, I::InnerY);
    col[0] = dx * li[0][0] + dy * li[1][0];
    col[1] = dx * li[0][1] + dy * li[1][1];
    col[2] = at(a, o, I::InnerVelocityX);
    col[3] = at(a, o, I::InnerVelocityY);
    col[4] = dx * (1.0 - li[0][0]) - dy * li[1][0] + at(a, o, I::OuterX);
    col[5] = -dx * li[0][1] + dy * (1.0 - li[1][1]) + at(a, o, I::OuterY);
    col[6] = at(a, o, I::OuterVelocityX);
    col[7] = at(a, o, I::OuterVelocityY);
    col[8] = at(a, o, I::OuterSpin);
  };
  auto outerFilm = [&](FilmOutput o, double* col) {
    const double dx = at(b, o, I::InnerX), dy = at(b, o, I::InnerY);
    for (int k = 0; k < 4; ++k) col[k] = 0.0;
    col[4] = dx * lo[0][0] + dy * lo[1][0];
    col[5] = dx * lo[0][1] + dy * lo[1][1];
    col[6] = at(b, o, I::InnerVelocityX);
    col[7] = at(b, o, I::InnerVelocityY);
    col[8] = at(b, o, I::InnerSpin);
  };
  double fxi[9], fyi[9], toi[9], fxo[9], fyo[9], tio[9];
  innerFilm(FilmOutput::ForceX, fxi);
  innerFilm(FilmOutput::ForceY, fyi);
  innerFilm(FilmOutput::TorqueOuter, toi);
  outerFilm(FilmOutput::ForceX, fxo);
  outerFilm(FilmOutput::ForceY, fyo);
  outerFilm(FilmOutput::TorqueInner, tio);
  for (int c = 0; c < FloatingRingSensitivities::kColumns; ++c) {
    s.d[0][c] = fxi[c];
    s.d[1][c] = fyi[c];
    s.d[2][c] = -fxi[c] + fxo[c];  // the inner film pushes the ring back
    s.d[3][c] = -fyi[c] + fyo[c];
    s.d[4][c] = toi[c] + tio[c];
  }
  s.valid = true;
  return s;
}

void FloatingRingBearing::setOperatingConditions(double innerViscosity, double innerTemperature,
                                                 double innerClearance, double outerViscosity,
                                                 double outerTemperature, double outerClearance) {
  inner_.setOperatingConditions(innerViscosity, innerTemperature, innerClearance);
  outer_.setOperatingConditions(outerViscosity, outerTemperature, outerClearance);
}

void FloatingRingBearing::saveState(double* out) const {
  inner_.saveState(out);
  outer_.saveState(out + inner_.stateSize());
}

void FloatingRingBearing::restoreState(const double* in) {
  inner_.restoreState(in);
  outer_.restoreState(in + inner_.stateSize());
}

void FloatingRingBearing::acceptStep() {
  inner_.acceptStep();
  outer_.acceptStep();
}

const FloatingRingLoads& FloatingRingBearing::collect() {
  const FilmResult& a = inner_.loads();
  const FilmResult& b = outer_.loads();
  loads_.forceOnJournal = a.forceOnInner;
  loads_.filmForceOnRing = {a.forceOnOuter.x + b.forceOnInner.x, a.forceOnOuter.y + b.forceOnInner.y};
  loads_.ringWeight = ringWeight();
  loads_.forceOnRing = {loads_.filmForceOnRing.x + loads_.ringWeight.x, loads_.filmForceOnRing.y + loads_.ringWeight.y};
  // The inner film's torque on its outer surface drives the ring, the outer film's on its
  // inner surface brakes it (docs/model.md#full-floating-ring-bearing).
  loads_.torqueOnRing = a.torqueOnOuter + b.torqueOnInner;
  loads_.converged = a.converged && b.converged;
  return loads_;
}

}  // namespace rotorsim
