#pragma once
// One full-floating ring bearing in the run-up (docs/model.md#full-floating-ring-bearing, paper Fig. 2): the journal
// turns in the ring bore (inner film), the ring floats and turns in the housing (outer film).
// Given the journal's and the ring's states it solves both films over a step from their last
// accepted state and returns what the equations of motion need:
//   m_R r''_R = F_inner->ring + F_outer->ring + m_R g
//   J_R w'_R  = M_inner->ring + M_outer->ring    (the inner film drives, the outer brakes)
// and the inner film's force on the journal. The housing is still, its centre the origin.
// The ring's equations of motion are here and only here: the run-up adds the contact
// forces to the films' and asks this class for the ring's accelerations.
//
// A film is solved at an eccentricity of at most kMaxFilmEccentricity of its clearance: the
// film equations have no solution at h <= 0, and a run-up must not stop there (the contact
// law, core/runup/ContactLaw.h, carries the load beyond; it starts at h_min = sigma, about
// 0.95 c_i). The films then see the gap of the limited eccentricity.
#include "core/film/ReynoldsSolver.h"

namespace rotorsim {

struct BodyMotion {  // centre position, velocity, rotation angle and spin of one body
  Vec2 position, velocity;
  double angle = 0.0;  // [rad]
  double spin = 0.0;   // [rad/s]
};

struct FloatingRingLoads {
  Vec2 forceOnJournal;           // from the inner film [N]
  Vec2 filmForceOnRing;          // both films [N]
  Vec2 ringWeight;               // m_R g [N]
  Vec2 forceOnRing;              // filmForceOnRing + ringWeight [N]
  double torqueOnRing = 0.0;     // both films, about the ring's axis [N m]
  bool converged = false;        // both films' Newton iterations
};

inline constexpr double kMaxFilmEccentricity = 0.995;

// d(FloatingRingLoads)/d(body states) of the films' last solves, by the chain rule through
// the films' kinematics (the eccentricity limit included). Rows: force on the journal x, y,
// force on the ring x, y, torque on the ring; columns: journal x, y, x', y', ring x, y,
// x', y', spin. The journal's spin is prescribed and the angles only place the holes: no
// columns. Contact is not included (RunUpSystem adds it).
struct FloatingRingSensitivities {
  static constexpr int kRows = 5, kColumns = 9;
  double d[kRows][kColumns] = {};
  bool valid = false;
};

class FloatingRingBearing {
 public:
  FloatingRingBearing(const FilmSpec& innerFilm, const FilmSpec& outerFilm, double ringMass,
                      double ringPolarInertia, Vec2 gravity);

  // Both films stationary (the run-up's initial state); their history is set from it.
  const FloatingRingLoads& solveStationary(const BodyMotion& journal, const BodyMotion& ring);
  // Both films over dt > 0 from their last accepted state; the history is not changed.
  const FloatingRingLoads& step(const BodyMotion& journal, const BodyMotion& ring, double dt);
  // Only the inner film over dt, combined with the outer film's last result: the journal's
  // state does not reach the outer film (the Jacobian's journal columns).
  const FloatingRingLoads& stepInnerFilm(const BodyMotion& journal, const BodyMotion& ring, double dt);
  // The last step becomes the films' history (call once per accepted integrator step).
  void acceptStep();
  // The sensitivities of the last step() or solveStationary() at these motions (the ones
  // that solve had), before acceptStep(). Allocates nothing.
  const FloatingRingSensitivities& sensitivities(const BodyMotion& journal, const BodyMotion& ring);

  // Viscosity [Pa s], temperature [K] and clearance [m] of each film (docs/model.md#oil-and-temperatures).
  void setOperatingConditions(double innerViscosity, double innerTemperature, double innerClearance,
                              double outerViscosity, double outerTemperature, double outerClearance);
  // Pressure at the inner film's hole mouths [Pa, absolute] (the centrifugal option).
  void setInnerHolePressure(double pressure) { inner_.setHolePressure(pressure); }
  // The films' histories for a checkpoint (inner, then outer).
  int stateSize() const { return inner_.stateSize() + outer_.stateSize(); }
  void saveState(double* out) const;
  void restoreState(const double* in);

  const FilmSpec& innerSpec() const { return inner_.spec(); }
  const FilmSpec& outerSpec() const { return outer_.spec(); }
  const FloatingRingLoads& loads() const { return loads_; }

  const FilmResult& innerFilm() const { return inner_.result(); }
  const FilmResult& outerFilm() const { return outer_.result(); }
  // The same without the fields (ReynoldsSolver::loads): what an evaluation reads.
  const FilmResult& innerLoads() const { return inner_.loads(); }
  const FilmResult& outerLoads() const { return outer_.loads(); }
  double ringMass() const { return ringMass_; }
  double ringPolarInertia() const { return ringInertia_; }
  Vec2 ringWeight() const { return {ringMass_ * gravity_.x, ringMass_ * gravity_.y}; }  // m_R g [N]
  // The ring's equations of motion, m_R r''_R = F and J_R w'_R = M: its accelerations
  // [m/s^2], [rad/s^2] under the total force F [N] and torque M [N m] on it (films, weight
  // and whatever else acts, e.g. contact). Linear, so they also map force derivatives.
  Vec2 ringAcceleration(Vec2 force) const { return {force.x / ringMass_, force.y / ringMass_}; }
  double ringSpinAcceleration(double torque) const { return torque / ringInertia_; }

 private:
  const FloatingRingLoads& collect();
  FilmKinematics innerKinematics(const BodyMotion& journal, const BodyMotion& ring) const;
  FilmKinematics outerKinematics(const BodyMotion& ring) const;

  ReynoldsSolver inner_, outer_;
  double ringMass_, ringInertia_;
  Vec2 gravity_;
  FloatingRingLoads loads_;
  FloatingRingSensitivities sensitivities_;
};

}  // namespace rotorsim
