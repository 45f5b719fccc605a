#pragma once
// What one floating-ring bearing gives the run-up at one state: the force terms on the
// journal and the ring, kept apart (films, the ring's weight, each contact) so that each can
// be recorded and inspected, their sums for the equations of motion, and per film what the
// recorder reads.
#include "core/film/FilmKinematics.h"

namespace rotorsim {

// What one film did at the state, for the recorder.
struct FilmChannels {
  Vec2 force;                 // film force on the inner body [N]
  double torqueInner = 0.0, torqueOuter = 0.0;  // [N m]
  double minGap = 0.0, maxPressure = 0.0, minFraction = 1.0;
  // Over fixed patches (core/film/FilmPatches.h). Not in a checkpoint: after a restore they
  // are those of the next accepted step.
  double minPatchFraction = 1.0, maxPatchPressure = 0.0;
  double clearance = 0.0;     // operating clearance [m]
  double viscosity = 0.0;     // operating dynamic viscosity [Pa s]
  // The film's mean temperature after the state's temperature update (table or network),
  // the one its next solve uses [K].
  double temperature = 0.0;
  bool contact = false;
  bool converged = true;
};

// The terms, each as it acts on the body named. The sums add them in one fixed order, so a
// state's total is the same number wherever it is formed.
struct BearingForces {
  Vec2 innerFilmOnJournal, innerContactOnJournal;  // [N]
  Vec2 filmsOnRing;          // both films [N]
  Vec2 ringWeight;           // m_R g [N]
  Vec2 innerContactOnRing;   // the journal's contact reaction [N]
  Vec2 outerContactOnRing;   // the housing's contact [N]
  double filmTorqueOnRing = 0.0, innerContactTorqueOnRing = 0.0, outerContactTorqueOnRing = 0.0;  // [N m]

  Vec2 onJournal() const {
    return {innerFilmOnJournal.x + innerContactOnJournal.x, innerFilmOnJournal.y + innerContactOnJournal.y};
  }
  Vec2 onRing() const {
    return {filmsOnRing.x + ringWeight.x + innerContactOnRing.x + outerContactOnRing.x,
            filmsOnRing.y + ringWeight.y + innerContactOnRing.y + outerContactOnRing.y};
  }
  double torqueOnRing() const { return filmTorqueOnRing + innerContactTorqueOnRing + outerContactTorqueOnRing; }
};

struct BearingEvaluation {
  BearingForces forces;
  // The sums of `forces`, as the equations of motion read them (and the checkpoint keeps).
  Vec2 journalForce, ringForce;  // [N]
  double ringTorque = 0.0;       // [N m]
  FilmChannels film[2];          // inner, outer
  bool ok = false;               // both films usable

  void sum() {
    journalForce = forces.onJournal();
    ringForce = forces.onRing();
    ringTorque = forces.torqueOnRing();
  }
};

}  // namespace rotorsim
