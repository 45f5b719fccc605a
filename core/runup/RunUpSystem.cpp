#include "core/runup/RunUpSystem.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include <fmt/format.h>

#include "core/InputError.h"
#include "core/rotor/FilmBearingLinearisation.h"
#include "core/runup/StationClearances.h"
#include "core/thermal/SteadyThermalSolver.h"

namespace rotorsim {

namespace {
// Finite-difference increments of the Jacobian's film columns: a fraction of the inner
// clearance (positions), of c_i times the rotor speed (velocities), of the ring speed. Big
// enough that the change in film force is ~1e3 times the film's Newton tolerance (1e-6).
constexpr double kPositionIncrement = 1e-3, kSpinIncrement = 1e-3;

FilmSetting filmSetting(CavitationModel model, int cellsCircumferential, int cellsAxial, const FilmConditions& c,
                        const OilModel& oil) {
  return {model, cellsCircumferential, cellsAxial, c.temperature, c.clearance,
          [&oil](double T) { return oil.dynamicViscosity(T); }};
}

// The linearisation's film options at a bearing's operating point (its static equilibrium).
FilmLinearisationOptions equilibriumOptions(CavitationModel model, int cellsCircumferential, int cellsAxial,
                                            const BearingOperatingPoint& op, const OilModel& oil) {
  FilmLinearisationOptions o;
  o.model = model;
  o.viscosity = [&oil](double T) { return oil.dynamicViscosity(T); };
  o.innerTemperature = op.inner.temperature;
  o.outerTemperature = op.outer.temperature;
  o.innerClearance = op.inner.clearance;
  o.outerClearance = op.outer.clearance;
  o.cellsCircumferential = cellsCircumferential;
  o.cellsAxial = cellsAxial;
  return o;
}

}  // namespace

double centrifugalHolePressure(double supplyPressure, double ambientPressure, double density, double spin,
                               double outerRadius, double innerRadius) {
  const double p = supplyPressure - 0.5 * density * spin * spin * (outerRadius * outerRadius - innerRadius * innerRadius);
  return std::max(p, ambientPressure);
}

RunUpSystem::RunUpSystem(const RotorModel& model, const ReducedRotor& reduced, const RunUpProfile& profile,
                         const RunUpSettings& settings, const TemperatureTable& table, ParallelFor* parallel)
    : model_(model), reduced_(reduced), profile_(profile), settings_(settings), table_(table),
      parallel_(parallel ? parallel : &serial_) {
  reducedSize_ = reduced.size();
  const Eigen::LDLT<Eigen::MatrixXd> m(reduced.mass);
  minv_ = m.solve(Eigen::MatrixXd::Identity(reducedSize_, reducedSize_));
  minvK_ = minv_ * reduced.stiffness;
  minvC_ = minv_ * reduced.damping;
  minvG_ = minv_ * reduced.gyroscopic;
  gravity_ = reduced.gravityForce;
  fullForce_.setZero(model.dofCount);
  unbalance_.setZero(reducedSize_);
  reducedForce_.setZero(reducedSize_);
  acceleration_.setZero(reducedSize_);
  gyroscopicWork_.setZero(reducedSize_);

  const double omegaMin = profile.minSpeed(), omegaMax = profile.maxSpeed();
  if (!thermalNetwork()) requireCoverage(table_, omegaMin / (2 * std::numbers::pi), omegaMax / (2 * std::numbers::pi));

  const ShaftMaterial steel;  // the contact partners' material (docs/model.md#rotor: steel)
  auto filmContact = [&](double length) {
    ContactParameters c = settings.contact;
    c.stiffness = settings.contactStiffness > 0 ? settings.contactStiffness
                                                : lineContactStiffness(steel.youngsModulus, steel.poissonRatio, length);
    return c;
  };
  oil_ = OilModel(settings.oil);  // one oil for the machine ([oil])
  for (size_t s = 0; s < model.bearings.size(); ++s) {
    const RotorBearingStation& st = model.bearings[s];
    if (st.type == SupportType::Plain)
      throw InputError(fmt::format("bearing {}: the run-up simulates floating-ring bearings; plain film bearings "
                                   "are not supported (use type = \"floating-ring\" or \"linear\")", st.name));
    if (st.type != SupportType::FloatingRing) continue;
    Bearing b(st);
    b.stationIndex = static_cast<int>(s);
    auto coordinate = [&](int dof) {
      for (size_t k = 0; k < reduced.boundaryDofs.size(); ++k)
        if (reduced.boundaryDofs[k] == dof) return reduced.boundaryCoordinate[k];
      throw std::invalid_argument("run-up: bearing dof is not a boundary dof of the reduction");
    };
    b.journalX = coordinate(st.dofX);
    b.journalY = coordinate(st.dofY);
    b.thermal = stationClearances(b.station, settings);
    b.innerContact = filmContact(b.station.innerLength());
    b.outerContact = filmContact(b.station.outerLength());
    const double startHz = profile.speed(profile.startTime()) / (2 * std::numbers::pi);
    if (thermalNetwork()) {
      b.network = std::make_unique<BearingThermalNetwork>(thermalNetworkGeometry(st), settings.thermalNetwork,
                                                          settings.oil, st.film.supplyTemperature);
      b.capacities = b.network->capacities();
      b.temperatures = startTemperatures(st, startHz);
      b.conditions = operatingPointOf(oil_, b.temperatures, b.thermal);
    } else {
      b.conditions = operatingPointAt(oil_, table_, b.thermal, startHz);
    }
    FilmSpec inner = b.station.innerFilm(filmSetting(settings.model, settings.innerCellsCircumferential,
                                                     settings.innerCellsAxial, b.conditions.inner, oil_));
    FilmSpec outer = b.station.outerFilm(filmSetting(settings.model, settings.outerCellsCircumferential,
                                                     settings.outerCellsAxial, b.conditions.outer, oil_));
    inner.stepTolerance = outer.stepTolerance = settings.filmStepTolerance;
    inner.timeScheme = outer.timeScheme =
        settings.filmTimeScheme == "bdf2" ? FilmTimeScheme::Bdf2 : FilmTimeScheme::BackwardEuler;
    b.films = std::make_unique<FloatingRingBearing>(inner, outer, b.station.ringMass(), b.station.ringPolarInertia(),
                                                    Vec2{0.0, -model.gravity});
    bearings_.push_back(std::move(b));
  }
  dimension_ = 2 * reducedSize_ + 6 * bearingCount();
  perturbed_.assign(dimension_, 0.0);
  trialState_.assign(dimension_, 0.0);
  acceptedState_.assign(dimension_, 0.0);
  columnIndex_.assign(bearingCount(), 0);
  columnStep_.assign(bearingCount(), 0.0);
  contactBefore_.assign(filmCount(), 0);
  job_.ok.assign(bearingCount(), 0);
}

BearingEvaluation& RunUpSystem::Bearing::at(Stage s) {
  switch (s) {
    case Stage::Trial: return trial;
    case Stage::JacobianBase: return jacobianBase;
    case Stage::JacobianColumn: return jacobianColumn;
    case Stage::Accepted: break;
  }
  return accepted;
}

const BearingEvaluation& RunUpSystem::Bearing::at(Stage s) const {
  return const_cast<Bearing*>(this)->at(s);
}

std::vector<double> RunUpSystem::absoluteTolerances(double tol) const {
  // Velocities are compared at the scale of the fastest whirl, 2 pi 3 kHz (tol * 2e4 /s).
  std::vector<double> a(dimension_, tol);
  for (int i = reducedSize_; i < 2 * reducedSize_; ++i) a[i] = 2e4 * tol;
  // Interior modes above the band of interest (1.25 x the top speed, the waterfall's upper
  // edge) stay in the model but out of the error test: they respond quasi-statically to
  // what excites them in the band, and resolving their own ringing (kicked by the journals
  // at near-contact whirl) would set the step (measured: 2 us with, see README).
  const double band = 1.25 * profile_.maxSpeed() / (2 * std::numbers::pi);
  const int nb = static_cast<int>(reduced_.boundaryDofs.size());
  for (int m = 0; m < reduced_.modeCount; ++m)
    if (reduced_.modeFrequencies[m] > band) a[nb + m] = a[reducedSize_ + nb + m] = 1e3;
  for (int b = 0; b < bearingCount(); ++b) {
    const int o = ringOffset(b);
    a[o + 2] = a[o + 3] = 2e4 * tol;
    a[o + 4] = 1.0;   // ring spin [rad/s]: 0.01 % of 1 kHz
    a[o + 5] = 1e3;   // ring angle: only places the holes; left out of the error test
  }
  return a;
}

void RunUpSystem::motions(int b, double t, std::span<const double> y, BodyMotion& journal, BodyMotion& ring) const {
  const Bearing& br = bearings_[b];
  journal.position = {y[br.journalX], y[br.journalY]};
  journal.velocity = {y[reducedSize_ + br.journalX], y[reducedSize_ + br.journalY]};
  journal.spin = profile_.speed(t);
  journal.angle = profile_.angle(t);
  const int o = ringOffset(b);
  ring.position = {y[o], y[o + 1]};
  ring.velocity = {y[o + 2], y[o + 3]};
  ring.spin = y[o + 4];
  ring.angle = y[o + 5];
}

// Contact on the true geometry (the films limit their eccentricity themselves).
void RunUpSystem::contactTerms(const Bearing& br, const BodyMotion& journal, const BodyMotion& ring,
                               ContactLoad& inner, ContactLoad& outer) const {
  ContactInput ic;
  ic.eccentricity = {journal.position.x - ring.position.x, journal.position.y - ring.position.y};
  ic.eccentricityRate = {journal.velocity.x - ring.velocity.x, journal.velocity.y - ring.velocity.y};
  ic.clearance = br.conditions.inner.clearance;
  ic.innerRadius = br.station.journalRadius();
  ic.innerSpin = journal.spin;
  ic.outerSpin = ring.spin;
  inner = contactLoad(br.innerContact, ic);
  ContactInput oc;
  oc.eccentricity = {ring.position.x, ring.position.y};
  oc.eccentricityRate = {ring.velocity.x, ring.velocity.y};
  oc.clearance = br.conditions.outer.clearance;
  oc.innerRadius = br.station.ringOuterRadius();
  oc.innerSpin = ring.spin;
  outer = contactLoad(br.outerContact, oc);
}

bool RunUpSystem::evaluateBearing(int b, double t, std::span<const double> y, double dt, FilmSolve how,
                                  BearingEvaluation& out) {
  Bearing& br = bearings_[b];
  BodyMotion journal, ring;
  motions(b, t, y, journal, ring);
  if (how == FilmSolve::Sensitivities) {
    br.sensitivities = br.films->sensitivities(journal, ring);
    return br.sensitivities.valid;
  }
  const double ci = br.conditions.inner.clearance, ca = br.conditions.outer.clearance;
  ContactLoad innerContact, outerContact;
  contactTerms(br, journal, ring, innerContact, outerContact);
  const Eigen::Vector2d innerEccentricity(journal.position.x - ring.position.x, journal.position.y - ring.position.y);
  const Eigen::Vector2d outerEccentricity(ring.position.x, ring.position.y);

  const FloatingRingLoads* loads = nullptr;
  switch (how) {
    case FilmSolve::Stationary: loads = &br.films->solveStationary(journal, ring); break;
    case FilmSolve::Step: loads = &br.films->step(journal, ring, dt); break;
    case FilmSolve::InnerOnly: loads = &br.films->stepInnerFilm(journal, ring, dt); break;
    case FilmSolve::Sensitivities: break;
  }
  const FilmResult& fi = br.films->innerLoads();
  const FilmResult& fo = br.films->outerLoads();
  // Per bearing (the bearings run on different threads); the outer film was not solved for
  // the inner film's Jacobian columns.
  br.newtonIterations += fi.newtonIterations + (how == FilmSolve::InnerOnly ? 0 : fo.newtonIterations);
  // Residual the integrator can live with when Newton stalls just short of its tolerance.
  auto usable = [](const FilmResult& r) { return r.converged || r.residualNorm <= 1e-5; };
  out.ok = usable(fi) && usable(fo);

  BearingForces& f = out.forces;
  f.innerFilmOnJournal = loads->forceOnJournal;
  f.innerContactOnJournal = {innerContact.forceOnInner.x(), innerContact.forceOnInner.y()};
  f.filmsOnRing = loads->filmForceOnRing;
  f.ringWeight = loads->ringWeight;
  f.innerContactOnRing = {-innerContact.forceOnInner.x(), -innerContact.forceOnInner.y()};
  f.outerContactOnRing = {outerContact.forceOnInner.x(), outerContact.forceOnInner.y()};
  f.filmTorqueOnRing = loads->torqueOnRing;
  f.innerContactTorqueOnRing = innerContact.torqueOnOuter;
  f.outerContactTorqueOnRing = outerContact.torqueOnInner;
  out.sum();
  const FilmResult* r[2] = {&fi, &fo};
  const ContactLoad* c[2] = {&innerContact, &outerContact};
  const double clearance[2] = {ci, ca};
  const double eccentricity[2] = {innerEccentricity.norm(), outerEccentricity.norm()};
  for (int k = 0; k < 2; ++k) {
    FilmChannels& ch = out.film[k];
    ch.force = r[k]->forceOnInner;
    ch.torqueInner = r[k]->torqueOnInner;
    ch.torqueOuter = r[k]->torqueOnOuter;
    // In contact the film sees a limited gap; the true one is c - |e| (<= sigma).
    ch.minGap = c[k]->inContact ? clearance[k] - eccentricity[k] : r[k]->minGap;
    ch.maxPressure = r[k]->maxPressure;
    ch.minFraction = r[k]->minFraction;
    ch.minPatchFraction = r[k]->minPatchFraction;
    ch.maxPatchPressure = r[k]->maxPatchPressure;
    ch.clearance = clearance[k];
    const FilmConditions& op = k == 0 ? br.conditions.inner : br.conditions.outer;
    ch.viscosity = op.dynamicViscosity;
    ch.temperature = op.temperature;
    ch.contact = c[k]->inContact;
    ch.converged = usable(*r[k]);
  }
  return out.ok;
}

void RunUpSystem::runJob(void* context, int b) {
  Job& j = *static_cast<Job*>(context);
  RunUpSystem& s = *j.self;
  Bearing& br = s.bearings_[b];
  j.ok[b] = s.evaluateBearing(b, j.t, j.y, j.dt, j.how, br.at(j.stage));  // (Sensitivities: writes none)
  if (j.stage == Stage::Accepted && j.how == FilmSolve::Step) {
    // The next step's film Jacobian from this solve, before it becomes the history.
    if (s.jacobianFromAcceptedSolve())
      s.evaluateBearing(b, j.t, j.y, j.dt, FilmSolve::Sensitivities, br.accepted);
    br.films->acceptStep();
  }
}

// The film block of the next step's Jacobian from the accepted solve, before it becomes the
// history: when asked for, and always for films without history (half-Sommerfeld and the
// short-bearing closed form have no storage term, so the film at the step's start, dt -> 0,
// is the accepted film itself and its base solve would only repeat that solve).
bool RunUpSystem::jacobianFromAcceptedSolve() const {
  if (settings_.filmJacobian != "exact") return false;
  return settings_.filmJacobianPoint == "accepted" || !filmsHaveHistory();
}

bool RunUpSystem::solveBearings(Stage stage, FilmSolve how, double t, std::span<const double> y, double dt) {
  job_.self = this;
  job_.t = t;
  job_.dt = dt;
  job_.y = y;
  job_.stage = stage;
  job_.how = how;
  parallel_->run(bearingCount(), &RunUpSystem::runJob, &job_);
  if (how != FilmSolve::Sensitivities) {
    filmSolves_ += (how == FilmSolve::InnerOnly ? 1 : 2) * bearingCount();
    trialCurrent_ = false;  // rhs() marks its own solves once they all succeeded
    filmsAtAccepted_ = false;  // onAccepted() marks its own
  }
  return std::all_of(job_.ok.begin(), job_.ok.end(), [](char ok) { return ok != 0; });
}

// ydot at (t, y) from the bearings' results for `stage`: the shaft's force terms (unbalance,
// gravity, each bearing's sum) added in this order, then the equations of motion.
void RunUpSystem::assemble(Stage stage, double t, std::span<const double> y, std::span<double> ydot) const {
  const int r = reducedSize_;
  const double omega = profile_.speed(t);
  fullForce_.setZero();
  addUnbalanceForce(model_, profile_.angle(t), omega, profile_.acceleration(t), fullForce_);
  unbalance_.noalias() = reduced_.transform.transpose() * fullForce_;
  reducedForce_ = unbalance_ + gravity_;
  for (const Bearing& b : bearings_) {
    const BearingEvaluation& e = b.at(stage);
    reducedForce_[b.journalX] += e.journalForce.x;
    reducedForce_[b.journalY] += e.journalForce.y;
  }
  const Eigen::Map<const Eigen::VectorXd> eta(y.data(), r), etaDot(y.data() + r, r);
  acceleration_.noalias() = minv_ * reducedForce_;
  acceleration_.noalias() -= minvK_ * eta;
  acceleration_.noalias() -= minvC_ * etaDot;
  gyroscopicWork_.noalias() = minvG_ * etaDot;  // into a work vector: no temporary per call
  acceleration_.noalias() -= omega * gyroscopicWork_;
  for (int i = 0; i < r; ++i) {
    ydot[i] = etaDot[i];
    ydot[r + i] = acceleration_[i];
  }
  for (int k = 0; k < bearingCount(); ++k) {
    const Bearing& b = bearings_[k];
    const BearingEvaluation& e = b.at(stage);
    const int o = ringOffset(k);
    const Vec2 a = b.films->ringAcceleration(e.ringForce);
    ydot[o] = y[o + 2];
    ydot[o + 1] = y[o + 3];
    ydot[o + 2] = a.x;
    ydot[o + 3] = a.y;
    ydot[o + 4] = b.films->ringSpinAcceleration(e.ringTorque);
    ydot[o + 5] = y[o + 4];
  }
}

void RunUpSystem::reducedUnbalance(Eigen::VectorXd& q) const {
  const double t = acceptedTime_;
  fullForce_.setZero();
  addUnbalanceForce(model_, profile_.angle(t), profile_.speed(t), profile_.acceleration(t), fullForce_);
  q.noalias() = reduced_.transform.transpose() * fullForce_;
}

bool RunUpSystem::filmsHaveHistory() const {
  return settings_.model != CavitationModel::HalfSommerfeld && settings_.model != CavitationModel::ShortBearing;
}

// "whole-step" films (RunUpSettings::filmStages): every stage of this attempt, its start
// included, sees the films advanced over the whole step h from the accepted history.
bool RunUpSystem::beginAttempt(double h) {
  attemptStep_ = settings_.filmStages == "whole-step" && filmsHaveHistory() ? h : 0.0;
  return attemptStep_ > 0.0;
}

bool RunUpSystem::rhs(double t, std::span<const double> y, std::span<double> ydot) {
  const double dt = attemptStep_ > 0.0 ? attemptStep_ : t - acceptedTime_;
  const bool atAccepted = attemptStep_ == 0.0 && dt <= 0.0 &&
                          std::memcmp(y.data(), acceptedState_.data(), sizeof(double) * dimension_) == 0;
  if (atAccepted) {
    assemble(Stage::Accepted, t, y, ydot);
    return true;
  }
  // A trial state at the accepted time itself (not the accepted state): the limit of a very
  // short film step, which freezes the lubricant fraction.
  if (!solveBearings(Stage::Trial, FilmSolve::Step, t, y, dt > 0.0 ? dt : 1e-9)) return false;
  trialCurrent_ = true;
  trialTime_ = t;
  trialStep_ = dt > 0.0 ? dt : 1e-9;
  std::copy(y.begin(), y.end(), trialState_.begin());
  assemble(Stage::Trial, t, y, ydot);
  return true;
}

bool RunUpSystem::jacobian(double t, std::span<const double> y, std::span<const double>, std::span<double> J) {
  const int n = dimension_, r = reducedSize_;
  Eigen::Map<Eigen::MatrixXd> jac(J.data(), n, n);
  jac.setZero();
  const double omega = profile_.speed(t);
  // Structure in closed form: d eta/dt = eta', d eta'/dt = -M^-1 (K eta + (C + Omega G) eta').
  jac.block(0, r, r, r).setIdentity();
  jac.block(r, 0, r, r) = -minvK_;
  jac.block(r, r, r, r) = -(minvC_ + omega * minvG_);
  for (int k = 0; k < bearingCount(); ++k) {
    const int o = ringOffset(k);
    jac(o, o + 2) = jac(o + 1, o + 3) = jac(o + 5, o + 4) = 1.0;
  }
  if (bearingCount() == 0) return true;

  const double dt = attemptStep_ > 0.0 ? attemptStep_ : std::max(t - acceptedTime_, 1e-9);
  const bool ok = settings_.filmJacobian == "exact" ? exactFilmJacobian(t, y, dt, jac)
                                                   : finiteDifferenceFilmJacobian(t, y, dt, jac);
  return ok && jac.allFinite();
}

// Films from their own adjoint sensitivities at (t, y): no film solves, besides the base
// point when rhs() has not just solved it. Contact by central differences of the contact
// law alone. Both enter through the journal forces (M_r^-1 columns) and the ring's equations.
bool RunUpSystem::exactFilmJacobian(double t, std::span<const double> y, double dt, Eigen::Map<Eigen::MatrixXd>& jac) {
  const int r = reducedSize_;
  const bool atTrial = trialCurrent_ && trialTime_ == t && trialStep_ == dt &&
                       std::memcmp(y.data(), trialState_.data(), sizeof(double) * dimension_) == 0;
  const bool atAccepted = jacobianFromAcceptedSolve() && filmsAtAccepted_ &&
                          std::memcmp(y.data(), acceptedState_.data(), sizeof(double) * dimension_) == 0;
  if (atAccepted) {
    for (const Bearing& br : bearings_)
      if (!br.sensitivities.valid) return false;
  } else {
    if (!atTrial && !solveBearings(Stage::JacobianBase, FilmSolve::Step, t, y, dt)) return false;
    if (!solveBearings(Stage::JacobianBase, FilmSolve::Sensitivities, t, y, dt)) return false;
  }
  const double omega = profile_.speed(t);
  constexpr int kRows = FloatingRingSensitivities::kRows, kCols = FloatingRingSensitivities::kColumns;
  for (int b = 0; b < bearingCount(); ++b) {
    const Bearing& br = bearings_[b];
    BodyMotion journal, ring;
    motions(b, t, y, journal, ring);
    const int o = ringOffset(b);
    const int index[kCols] = {br.journalX, br.journalY, r + br.journalX, r + br.journalY, o, o + 1, o + 2, o + 3, o + 4};
    double d[kRows][kCols];
    std::copy(&br.sensitivities.d[0][0], &br.sensitivities.d[0][0] + kRows * kCols, &d[0][0]);
    // Contact: central differences of the contact law, where a film is in contact.
    ContactLoad ci0, co0;
    contactTerms(br, journal, ring, ci0, co0);
    if (ci0.inContact || co0.inContact) {
      const double ci = br.conditions.inner.clearance;
      const double vScale = ci * std::max(omega, 2 * std::numbers::pi * 100.0);
      double* field[kCols] = {&journal.position.x, &journal.position.y, &journal.velocity.x, &journal.velocity.y,
                              &ring.position.x,    &ring.position.y,    &ring.velocity.x,    &ring.velocity.y,
                              &ring.spin};
      for (int c = 0; c < kCols; ++c) {
        const double h = c == 8 ? kSpinIncrement * std::max(std::abs(ring.spin), 10.0)
                                : kPositionIncrement * ((c % 4) >= 2 ? vScale : ci);
        const double saved = *field[c];
        ContactLoad ip, op, im, om;
        *field[c] = saved + h;
        contactTerms(br, journal, ring, ip, op);
        *field[c] = saved - h;
        contactTerms(br, journal, ring, im, om);
        *field[c] = saved;
        const double s = 1.0 / (2 * h);
        d[0][c] += (ip.forceOnInner.x() - im.forceOnInner.x()) * s;
        d[1][c] += (ip.forceOnInner.y() - im.forceOnInner.y()) * s;
        d[2][c] += (op.forceOnInner.x() - om.forceOnInner.x() - ip.forceOnInner.x() + im.forceOnInner.x()) * s;
        d[3][c] += (op.forceOnInner.y() - om.forceOnInner.y() - ip.forceOnInner.y() + im.forceOnInner.y()) * s;
        d[4][c] += (ip.torqueOnOuter + op.torqueOnInner - im.torqueOnOuter - om.torqueOnInner) * s;
      }
    }
    for (int c = 0; c < kCols; ++c) {
      const int col = index[c];
      jac.block(r, col, r, 1) += minv_.col(br.journalX) * d[0][c] + minv_.col(br.journalY) * d[1][c];
      const Vec2 dRing = br.films->ringAcceleration({d[2][c], d[3][c]});
      jac(o + 2, col) += dRing.x;
      jac(o + 3, col) += dRing.y;
      jac(o + 4, col) += br.films->ringSpinAcceleration(d[4][c]);
    }
  }
  return true;
}

// Films by forward differences over the few bearing states. The base point: this (t, y),
// solved again.
bool RunUpSystem::finiteDifferenceFilmJacobian(double t, std::span<const double> y, double dt,
                                               Eigen::Map<Eigen::MatrixXd>& jac) {
  const int r = reducedSize_;
  const double omega = profile_.speed(t);
  if (!solveBearings(Stage::JacobianBase, FilmSolve::Step, t, y, dt)) return false;
  std::copy(y.begin(), y.end(), perturbed_.begin());
  // Columns per bearing: the journal's x, y, x', y' (inner film only: first, while the outer
  // film's last solve is still the base), then the ring's x, y, x', y', omega. The ring angle
  // only turns the holes: its column is left out (a W-method keeps its order).
  for (int col = 0; col < 9; ++col) {
    std::vector<int>& index = columnIndex_;
    std::vector<double>& step = columnStep_;
    for (int b = 0; b < bearingCount(); ++b) {
      const Bearing& br = bearings_[b];
      const int o = ringOffset(b);
      const double ci = br.conditions.inner.clearance;
      const double vScale = ci * std::max(omega, 2 * std::numbers::pi * 100.0);
      switch (col) {
        case 0: index[b] = br.journalX; step[b] = kPositionIncrement * ci; break;
        case 1: index[b] = br.journalY; step[b] = kPositionIncrement * ci; break;
        case 2: index[b] = r + br.journalX; step[b] = kPositionIncrement * vScale; break;
        case 3: index[b] = r + br.journalY; step[b] = kPositionIncrement * vScale; break;
        case 4: index[b] = o; step[b] = kPositionIncrement * ci; break;
        case 5: index[b] = o + 1; step[b] = kPositionIncrement * ci; break;
        case 6: index[b] = o + 2; step[b] = kPositionIncrement * vScale; break;
        case 7: index[b] = o + 3; step[b] = kPositionIncrement * vScale; break;
        default: index[b] = o + 4; step[b] = kSpinIncrement * std::max(std::abs(y[o + 4]), 10.0); break;
      }
      perturbed_[index[b]] += step[b];
    }
    const bool ok = solveBearings(Stage::JacobianColumn, col < 4 ? FilmSolve::InnerOnly : FilmSolve::Step, t,
                                  perturbed_, dt);
    for (int b = 0; b < bearingCount(); ++b) perturbed_[index[b]] = y[index[b]];
    if (!ok) return false;
    for (int b = 0; b < bearingCount(); ++b) {
      const Bearing& br = bearings_[b];
      const BearingEvaluation &e = br.jacobianColumn, &e0 = br.jacobianBase;
      const double h = step[b];
      const double dFx = (e.journalForce.x - e0.journalForce.x) / h, dFy = (e.journalForce.y - e0.journalForce.y) / h;
      const int c = index[b];
      jac.block(r, c, r, 1) += minv_.col(br.journalX) * dFx + minv_.col(br.journalY) * dFy;
      const int o = ringOffset(b);
      // The ring's equations of motion are linear in force and torque: they map the
      // difference quotients as they map the forces.
      const Vec2 dRing = br.films->ringAcceleration(
          {(e.ringForce.x - e0.ringForce.x) / h, (e.ringForce.y - e0.ringForce.y) / h});
      jac(o + 2, c) += dRing.x;
      jac(o + 3, c) += dRing.y;
      jac(o + 4, c) += br.films->ringSpinAcceleration((e.ringTorque - e0.ringTorque) / h);
    }
  }
  return true;
}

void RunUpSystem::onAccepted(double t, std::span<const double> y, double dt) {
  attemptStep_ = 0.0;
  // The films at the accepted state become the history (one more solve: the accepted state
  // of a Rosenbrock step is not one of its stages).
  for (int f = 0; f < filmCount(); ++f) contactBefore_[f] = film(f).contact;
  solveBearings(Stage::Accepted, FilmSolve::Step, t, y, dt);  // an unusable film is counted, not refused
  for (int f = 0; f < filmCount(); ++f) {
    if (film(f).contact && !contactBefore_[f]) ++contactOnsets_;
    if (!film(f).converged) ++nonConverged_;
  }
  acceptedTime_ = t;
  std::copy(y.begin(), y.end(), acceptedState_.begin());
  if (thermalNetwork()) advanceTemperatures(t, y, dt);
  updateConditions(t, y);
  filmsAtAccepted_ = true;
}

// The network's temperatures at the start: the steady network at the start speed with the
// run's film model and grids (films at their static equilibrium), or the supply's.
BearingTemperatures RunUpSystem::startTemperatures(const RotorBearingStation& st, double startHz) const {
  const double Ts = st.film.supplyTemperature;
  if (settings_.thermalStart == "supply") return {Ts, Ts, Ts, Ts, Ts};
  SteadyThermalOptions o;
  o.oil = settings_.oil;
  o.model = settings_.model;
  o.innerCellsCircumferential = settings_.innerCellsCircumferential;
  o.innerCellsAxial = settings_.innerCellsAxial;
  o.outerCellsCircumferential = settings_.outerCellsCircumferential;
  o.outerCellsAxial = settings_.outerCellsAxial;
  o.network = settings_.thermalNetwork;
  o.alphaShaft = settings_.alphaShaft;
  o.alphaRing = settings_.alphaRing;
  o.alphaHousing = settings_.alphaHousing;
  o.assemblyTemperature = settings_.assemblyTemperature;
  try {
    SteadyThermalSolver steady(st, model_.gravity, o);
    return steady.solve(startHz).temperatures;
  } catch (const InputError& e) {
    throw InputError(fmt::format("thermal.initial_temperatures = \"steady\": {}", e.what()));
  }
}

// Heat sources of each film at the accepted state: P = -(M_inner w_inner + M_outer w_outer)
// of its two surfaces (journal at Omega, ring at omega_R, housing still), as the steady
// network takes them (core/thermal/FloatingRingEquilibrium.h), and its side flow. A side flow
// into the film over its edges (a squeezed transient can draw oil in) carries no enthalpy
// out: it counts as zero. The viscosities and clearances are those the films were solved at,
// so the network's friction powers follow the viscosity from there. Contact friction is not a
// heat source of the network (a film in contact is a failed run-up anyway).
void RunUpSystem::advanceTemperatures(double t, std::span<const double> y, double dt) {
  const double omega = profile_.speed(t);
  for (int k = 0; k < bearingCount(); ++k) {
    Bearing& b = bearings_[k];
    const double ringSpin = y[ringOffset(k) + 4];
    const FilmChannels &fi = b.accepted.film[0], &fo = b.accepted.film[1];
    FilmHeatSources src;
    src.innerFriction = -(fi.torqueInner * omega + fi.torqueOuter * ringSpin);
    src.outerFriction = -(fo.torqueInner * ringSpin);
    src.innerViscosity = b.conditions.inner.dynamicViscosity;
    src.outerViscosity = b.conditions.outer.dynamicViscosity;
    src.innerFlow = std::max(b.films->innerLoads().sideFlow, 0.0);
    src.outerFlow = std::max(b.films->outerLoads().sideFlow, 0.0);
    src.innerClearance = b.conditions.inner.clearance;
    src.outerClearance = b.conditions.outer.clearance;
    try {
      b.temperatures = b.network->step(src, b.temperatures, dt, b.capacities).temperatures;
    } catch (const InputError& e) {
      throw InputError(fmt::format("bearing {} at t = {:.6f} s ({:.1f} Hz): {}", b.station.name(), t,
                                   omega / (2 * std::numbers::pi), e.what()));
    }
  }
}

void RunUpSystem::updateConditions(double t, std::span<const double> y) {
  const double hz = profile_.speed(t) / (2 * std::numbers::pi);
  for (int k = 0; k < bearingCount(); ++k) {
    Bearing& b = bearings_[k];
    b.conditions = b.network ? operatingPointOf(oil_, b.temperatures, b.thermal)
                             : operatingPointAt(oil_, table_, b.thermal, hz);
    b.films->setOperatingConditions(b.conditions.inner.dynamicViscosity, b.conditions.inner.temperature,
                                    b.conditions.inner.clearance, b.conditions.outer.dynamicViscosity,
                                    b.conditions.outer.temperature, b.conditions.outer.clearance);
    if (settings_.centrifugalHolePressure && !y.empty())
      b.films->setInnerHolePressure(centrifugalHolePressure(b.station.supplyPressure(), b.station.ambientPressure(),
                                                            b.conditions.outer.density, y[ringOffset(k) + 4],
                                                            b.station.ringOuterRadius(), b.station.ringBoreRadius()));
  }
}

std::vector<double> RunUpSystem::initialState(double t0) {
  std::vector<double> y(dimension_, 0.0);
  const double omega = profile_.speed(t0);
  updateConditions(t0, {});
  const int r = reducedSize_;
  // Journal and ring positions and the ring speed from the stations' static equilibria.
  Eigen::VectorXd boundary = Eigen::VectorXd::Zero(r);
  std::vector<char> fixed(r, 0);
  for (int k = 0; k < bearingCount(); ++k) {
    const Bearing& b = bearings_[k];
    // Equilibrium only: the coarser (outer film's) grid for both films.
    const FilmBearingCoefficients c = linearisedFilmCoefficients(
        model_, b.stationIndex, omega,
        equilibriumOptions(settings_.model, settings_.outerCellsCircumferential, settings_.outerCellsAxial, b.conditions,
                           oil_));
    const int off = ringOffset(k);
    y[off] = c.ringEccentricityX;
    y[off + 1] = c.ringEccentricityY;
    y[off + 4] = c.ringSpeed;
    boundary[b.journalX] = c.ringEccentricityX + c.innerEccentricityX;
    boundary[b.journalY] = c.ringEccentricityY + c.innerEccentricityY;
    fixed[b.journalX] = fixed[b.journalY] = 1;
  }
  // The rest of the shaft: static under gravity with the journals held there,
  // K_ff eta_f = g_f - K_fb eta_b.
  std::vector<int> freeIdx;
  for (int i = 0; i < r; ++i)
    if (!fixed[i]) freeIdx.push_back(i);
  if (!freeIdx.empty()) {
    const int nf = static_cast<int>(freeIdx.size());
    Eigen::MatrixXd Kff(nf, nf);
    Eigen::VectorXd rhsF(nf);
    for (int a = 0; a < nf; ++a) {
      rhsF[a] = gravity_[freeIdx[a]] - reduced_.stiffness.row(freeIdx[a]).dot(boundary);
      for (int c = 0; c < nf; ++c) Kff(a, c) = reduced_.stiffness(freeIdx[a], freeIdx[c]);
    }
    const Eigen::VectorXd etaF = Kff.fullPivLu().solve(rhsF);
    for (int a = 0; a < nf; ++a) boundary[freeIdx[a]] = etaF[a];
  }
  for (int i = 0; i < r; ++i) y[i] = boundary[i];
  updateConditions(t0, y);  // the holes' pressure at the equilibrium ring speeds
  solveBearings(Stage::Accepted, FilmSolve::Stationary, t0, y, 0.0);
  acceptedTime_ = t0;
  acceptedState_ = y;
  return y;
}

void RunUpSystem::restartAt(double t0, std::span<const double> y0) {
  if (static_cast<int>(y0.size()) != dimension_) throw std::invalid_argument("run-up: initial state has the wrong size");
  updateConditions(t0, y0);  // temperatures, clearances and hole pressure of t0 and y0
  solveBearings(Stage::Accepted, FilmSolve::Stationary, t0, y0, 0.0);
  acceptedTime_ = t0;
  std::copy(y0.begin(), y0.end(), acceptedState_.begin());
}

long RunUpSystem::newtonIterations() const {
  long n = 0;
  for (const Bearing& b : bearings_) n += b.newtonIterations;
  return n;
}

const FilmResult& RunUpSystem::filmResult(int f) const {
  return f % 2 == 0 ? bearings_[f / 2].films->innerFilm() : bearings_[f / 2].films->outerFilm();
}

void RunUpSystem::shaftDisplacements(std::span<const double> y, Eigen::VectorXd& q) const {
  q.noalias() = reduced_.transform * Eigen::Map<const Eigen::VectorXd>(y.data(), reducedSize_);
}

void RunUpSystem::shaftVelocities(std::span<const double> y, Eigen::VectorXd& v) const {
  v.noalias() = reduced_.transform * Eigen::Map<const Eigen::VectorXd>(y.data() + reducedSize_, reducedSize_);
}

RunUpSystemState RunUpSystem::state() const {
  RunUpSystemState s;
  s.acceptedTime = acceptedTime_;
  s.filmSolves = filmSolves_;
  s.contactOnsets = contactOnsets_;
  s.nonConverged = nonConverged_;
  s.acceptedState = acceptedState_;
  for (const Bearing& b : bearings_) {
    BearingCheckpoint c;
    c.filmHistories.resize(b.films->stateSize());
    b.films->saveState(c.filmHistories.data());
    c.journalForce = b.accepted.journalForce;
    c.ringForce = b.accepted.ringForce;
    c.ringTorque = b.accepted.ringTorque;
    c.film[0] = b.accepted.film[0];
    c.film[1] = b.accepted.film[1];
    if (b.network) {
      const BearingTemperatures& T = b.temperatures;
      c.temperatures = {T.innerFilm, T.outerFilm, T.ring, T.shaft, T.housing};
    }
    s.bearings.push_back(std::move(c));
  }
  return s;
}

void RunUpSystem::restoreState(double t, std::span<const double> y, std::span<const double> flat) {
  std::vector<int> historySizes;
  for (const Bearing& b : bearings_) historySizes.push_back(b.films->stateSize());
  const RunUpSystemState s = RunUpSystemState::parse(flat, dimension_, historySizes, thermalNetwork() ? 5 : 0);
  if (s.acceptedTime != t || !std::equal(y.begin(), y.end(), s.acceptedState.begin()))
    throw InputError("run-up checkpoint: its state does not match its integrator state");
  acceptedTime_ = s.acceptedTime;
  filmsAtAccepted_ = false;  // the films' solves are not in a checkpoint
  filmSolves_ = s.filmSolves;
  contactOnsets_ = s.contactOnsets;
  nonConverged_ = s.nonConverged;
  std::copy(s.acceptedState.begin(), s.acceptedState.end(), acceptedState_.begin());
  for (int k = 0; k < bearingCount(); ++k)
    if (Bearing& b = bearings_[k]; b.network) {
      const std::vector<double>& T = s.bearings[k].temperatures;  // RunUpSystemState.h's order
      b.temperatures.innerFilm = T[0];
      b.temperatures.outerFilm = T[1];
      b.temperatures.ring = T[2];
      b.temperatures.shaft = T[3];
      b.temperatures.housing = T[4];
    }
  updateConditions(t, y);  // the films' conditions from the table or the networks' temperatures
  for (int k = 0; k < bearingCount(); ++k) {
    Bearing& b = bearings_[k];
    const BearingCheckpoint& c = s.bearings[k];
    b.films->restoreState(c.filmHistories.data());
    BearingEvaluation& e = b.accepted;
    e.journalForce = c.journalForce;
    e.ringForce = c.ringForce;
    e.ringTorque = c.ringTorque;
    e.film[0] = c.film[0];
    e.film[1] = c.film[1];
    e.ok = true;
    restoreForceTerms(b);
  }
}

// The accepted force terms from the checkpoint's sums and film channels: the films' from
// the channels (a film's force on its outer body is the reverse of that on its inner one),
// the weight from the ring, a contact's as what remains of the sum when its film is in
// contact, zero when not.
void RunUpSystem::restoreForceTerms(Bearing& b) {
  BearingEvaluation& e = b.accepted;
  BearingForces& f = e.forces;
  const FilmChannels &in = e.film[0], &out = e.film[1];
  f.innerFilmOnJournal = in.force;
  f.filmsOnRing = {-in.force.x + out.force.x, -in.force.y + out.force.y};
  f.ringWeight = b.films->ringWeight();
  f.filmTorqueOnRing = in.torqueOuter + out.torqueInner;
  f.innerContactOnJournal = f.innerContactOnRing = f.outerContactOnRing = {0.0, 0.0};
  f.innerContactTorqueOnRing = f.outerContactTorqueOnRing = 0.0;
  if (in.contact) {
    f.innerContactOnJournal = {e.journalForce.x - in.force.x, e.journalForce.y - in.force.y};
    f.innerContactOnRing = {-f.innerContactOnJournal.x, -f.innerContactOnJournal.y};
  }
  if (out.contact)
    f.outerContactOnRing = {e.ringForce.x - (f.filmsOnRing.x + f.ringWeight.x + f.innerContactOnRing.x),
                            e.ringForce.y - (f.filmsOnRing.y + f.ringWeight.y + f.innerContactOnRing.y)};
  // The two contacts' torques are one sum in the checkpoint: it goes to the outer contact
  // when both films are in contact.
  const double contactTorque = e.ringTorque - f.filmTorqueOnRing;
  if (out.contact) f.outerContactTorqueOnRing = contactTorque;
  else if (in.contact) f.innerContactTorqueOnRing = contactTorque;
}

}  // namespace rotorsim
