#include "core/runup/RunUpSimulation.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <tuple>
#include <type_traits>

#include <fmt/format.h>

#include "core/InputError.h"
#include "core/record/RunChannels.h"

namespace rotorsim {

namespace {

// Run-file names of the shaft DOF: a sensor's node by the sensor ("S2.x"), a bearing's
// journal node "B1.shaft.x", any other node by its number ("n07.theta_x").
std::vector<std::string> shaftDofNames(const RotorModel& m) {
  std::vector<std::string> names(m.dofCount);
  const char* component[4] = {"x", "y", "theta_x", "theta_y"};
  for (size_t node = 0; node < m.nodeDofs.size(); ++node) {
    std::string label = fmt::format("n{:02d}", node);
    for (const RotorBearingStation& b : m.bearings)
      if (b.node == static_cast<int>(node)) label = b.name + ".shaft";
    for (const RotorSensorStation& s : m.sensors)
      if (s.node == static_cast<int>(node)) label = s.name;
    for (int c = 0; c < 4; ++c)
      if (m.nodeDofs[node][c] >= 0) names[m.nodeDofs[node][c]] = label + "." + component[c];
  }
  return names;
}

// Where each per-film channel of the record (core/record/RunChannels.h) takes its value from
// in the films' last accepted step: one line per channel.
template <class Value>
struct FilmSource {
  std::vector<Value> RunSample::*channel;
  Value (*value)(const FilmChannels&);
};
constexpr std::tuple kFilmSources{
    FilmSource<double>{&RunSample::filmForceX, [](const FilmChannels& c) { return c.force.x; }},
    FilmSource<double>{&RunSample::filmForceY, [](const FilmChannels& c) { return c.force.y; }},
    FilmSource<double>{&RunSample::torqueInner, [](const FilmChannels& c) { return c.torqueInner; }},
    FilmSource<double>{&RunSample::torqueOuter, [](const FilmChannels& c) { return c.torqueOuter; }},
    FilmSource<double>{&RunSample::minGap, [](const FilmChannels& c) { return c.minGap; }},
    FilmSource<double>{&RunSample::maxPressure, [](const FilmChannels& c) { return c.maxPressure; }},
    FilmSource<double>{&RunSample::minFraction, [](const FilmChannels& c) { return c.minFraction; }},
    FilmSource<double>{&RunSample::minPatchFraction, [](const FilmChannels& c) { return c.minPatchFraction; }},
    FilmSource<double>{&RunSample::maxPatchPressure, [](const FilmChannels& c) { return c.maxPatchPressure; }},
    FilmSource<std::uint8_t>{&RunSample::contact,
                             [](const FilmChannels& c) { return static_cast<std::uint8_t>(c.contact ? 1 : 0); }},
    FilmSource<double>{&RunSample::clearance, [](const FilmChannels& c) { return c.clearance; }},
    FilmSource<double>{&RunSample::viscosity, [](const FilmChannels& c) { return c.viscosity; }},
    FilmSource<double>{&RunSample::temperature, [](const FilmChannels& c) { return c.temperature; }},
};

template <class A, class B>
constexpr bool sameMember(A a, B b) {
  if constexpr (std::is_same_v<A, B>) return a == b;
  else return false;
}

// Every per-film channel of the record has exactly one source, and every source is a
// per-film channel: a channel added to the table without its source does not compile.
constexpr bool filmSourcesMatchTheRecord() {
  bool ok = true;
  int filmChannels = 0;
  forEachRunChannel([&](const auto& channel, std::size_t) {
    if (channel.shape != ChannelShape::PerFilm) return;
    ++filmChannels;
    int sources = 0;
    std::apply([&](const auto&... src) { ((sources += sameMember(src.channel, channel.inSample) ? 1 : 0), ...); },
               kFilmSources);
    ok = ok && sources == 1;
  });
  return ok && filmChannels == static_cast<int>(std::tuple_size_v<decltype(kFilmSources)>);
}
static_assert(filmSourcesMatchTheRecord(), "each per-film run channel needs one source in kFilmSources");

}  // namespace

RunUpSimulation::RunUpSimulation(const RotorModel& model, const RunUpSettings& settings, const RunUpProfile& profile,
                                 const TemperatureTable& table, ParallelFor* parallel)
    : model_(model), settings_(settings), profile_(profile) {
  const RunUpSettings& s = settings_;
  if (!parseIntegratorMethod(s.integrator, method_) || !integratorMethodAvailable(method_))
    throw InputError(fmt::format("runup.integrator = \"{}\": not available in this build", s.integrator));
  std::vector<int> boundary;
  for (const RotorBearingStation& b : model_.bearings)
    if (b.type == SupportType::FloatingRing) {
      boundary.push_back(b.dofX);
      boundary.push_back(b.dofY);
    }
  // Without film bearings the shaft is held by linear supports, possibly cross-coupled
  // (non-symmetric K): no reduction then.
  double cutoff = boundary.empty() ? 0.0 : s.reductionCutoffHz;
  reduced_ = craigBamptonReduction(model_, boundary, cutoff);
  system_ = std::make_unique<RunUpSystem>(model_, reduced_, profile_, s, table, parallel);
  IntegratorOptions o;
  o.relativeTolerance = s.relativeTolerance;
  o.absoluteTolerances = system_->absoluteTolerances(s.displacementTolerance);
  o.jacobianReuse = s.resolvedJacobianReuse();
  integrator_ = makeTimeIntegrator(method_, *system_, o);
  q_.setZero(model_.dofCount);

  // The run file's layout.
  layout_.dofNames = shaftDofNames(model_);
  for (int b = 0; b < system_->bearingCount(); ++b) {
    const std::string& n = system_->bearingName(b);
    layout_.dofNames.push_back(n + ".ring.x");
    layout_.dofNames.push_back(n + ".ring.y");
    layout_.ringNames.push_back(n);
    const FloatingRingBearing& br = system_->bearing(b);
    for (int k = 0; k < 2; ++k) {
      const FilmSpec& f = k == 0 ? br.innerSpec() : br.outerSpec();
      layout_.filmNames.push_back(n + (k == 0 ? ".inner" : ".outer"));
      layout_.filmCellsCircumferential.push_back(f.cellsCircumferential);
      layout_.filmCellsAxial.push_back(f.cellsAxial);
      RunFilmGeometry g;
      g.bearing = n;
      g.radius = f.radius;
      g.length = f.length;
      g.clearance = f.clearance;
      g.innerX = k == 0 ? n + ".shaft.x" : n + ".ring.x";
      g.innerY = k == 0 ? n + ".shaft.y" : n + ".ring.y";
      if (k == 0) {
        g.outerX = n + ".ring.x";
        g.outerY = n + ".ring.y";
      }
      layout_.filmGeometry.push_back(g);
    }
  }
  layout_.sampleRate = s.sampleRate;
  layout_.fieldInterval = s.fieldInterval;
}

const char* RunUpSimulation::integratorName() const { return integratorMethodName(method_); }

void RunUpSimulation::start() {
  const std::vector<double> y0 = system_->initialState(profile_.startTime());
  integrator_->initialize(profile_.startTime(), y0);
}

void RunUpSimulation::startAt(std::span<const double> y0) {
  system_->initialState(profile_.startTime());  // films' conditions and history ...
  system_->restartAt(profile_.startTime(), y0);  // ... then at the given state
  integrator_->initialize(profile_.startTime(), y0);
}

void RunUpSimulation::startAt(double t0, std::span<const double> y0) {
  system_->restartAt(t0, y0);
  integrator_->initialize(t0, y0);
}

std::vector<double> RunUpSimulation::state() const {
  const auto y = integrator_->state();
  return {y.begin(), y.end()};
}

RunCheckpoint RunUpSimulation::checkpoint() const {
  RunCheckpoint c;
  c.time = integrator_->time();
  const auto y = integrator_->state();
  c.names = {"state", "controller", "system"};
  c.values = {std::vector<double>(y.begin(), y.end()), integrator_->controllerState(), system_->saveState()};
  return c;
}

void RunUpSimulation::restore(const RunCheckpoint& c) {
  const std::vector<double>* y = c.find("state");
  const std::vector<double>* ctl = c.find("controller");
  const std::vector<double>* sys = c.find("system");
  if (!y || !ctl || !sys || static_cast<int>(y->size()) != system_->dimension())
    throw InputError("run-up checkpoint: does not belong to this configuration");
  system_->restoreState(c.time, *y, *sys);
  integrator_->restore(c.time, *y, *ctl);
}

void RunUpSimulation::advanceTo(double t) { integrator_->advanceTo(t); }

void RunUpSimulation::fillSample(RunSample& s) {
  const double t = integrator_->time();
  const auto y = integrator_->state();
  s.time = t;
  s.rotorSpeed = profile_.speed(t) / (2 * std::numbers::pi);
  system_->shaftDisplacements(y, q_);
  const int n = model_.dofCount;
  for (int i = 0; i < n; ++i) s.dof[i] = q_[i];
  system_->shaftVelocities(y, q_);
  for (int i = 0; i < n; ++i) s.dofVelocity[i] = q_[i];
  for (int b = 0; b < system_->bearingCount(); ++b) {
    const int o = system_->ringOffset(b);
    s.dof[n + 2 * b] = y[o];
    s.dof[n + 2 * b + 1] = y[o + 1];
    s.dofVelocity[n + 2 * b] = y[o + 2];
    s.dofVelocity[n + 2 * b + 1] = y[o + 3];
    s.ringSpeed[b] = y[o + 4] / (2 * std::numbers::pi);
    const BearingTemperatures& T = system_->operatingPoint(b).temperatures;
    s.ringTemperature[b] = T.ring;
    s.shaftTemperature[b] = T.shaft;
    s.housingTemperature[b] = T.housing;
  }
  for (int f = 0; f < system_->filmCount(); ++f) {
    const FilmChannels& c = system_->film(f);
    std::apply([&](const auto&... src) { (((s.*src.channel)[f] = src.value(c)), ...); }, kFilmSources);
  }
}

}  // namespace rotorsim
