// rotorsim converge: how much of a run-up's answer in one time window is numerics. The
// run-up goes to T0 once at the config's numerics; from that state the window [T0, T1] is
// integrated again on each of 2-5 successively refined levels, and each output of the window
// (core/post/WindowOutputs.h) gets its observed order, Richardson's extrapolation and Roache's
// GCI (core/numerics/GridConvergenceIndex.h). Writes DIR/converge.json, DIR/converge.png and
// a table on stdout.
//
// Levels (k = 0 is the config's numerics):
//   grid   both films' grids x2 in each direction per level; representative step h_k = 2^-k
//   grid-circumferential, grid-axial: x2 in that direction only (which one carries the error)
//   time   relative and displacement tolerances /10 per level, and a fresh finite-difference
//          Jacobian every step on levels k >= 1 (a Jacobian reused across steps of other
//          lengths is a poor W-matrix: it makes the error control, not the step, the limit);
//          h_k = the level's mean accepted step over the window
//   both   both at once; h_k = 2^-k (the grid's ratio)
// With --from RUN the state at T0 is that recorded in RUN/run.h5 at the sample T0
// (core/runup/RecordedState.h) and the config is the run's own: a late window of a run
// already made costs only its levels.
// Every level starts from the same state at T0 with its films stationary there
// (RunUpSimulation::startAt): a film history cannot be carried between grids without
// inventing the cavitated regions' lubricant content, so none is carried on any level, and
// the coarsest level starts exactly like the finest.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/RunNumerics.h"
#include "app/RunUpJob.h"
#include "app/WorkerPool.h"
#include "core/InputError.h"
#include "core/config/RotorConfig.h"
#include "core/io/RunFile.h"
#include "core/numerics/GridConvergenceIndex.h"
#include "core/post/WindowOutputs.h"
#include "core/runup/RecordedState.h"
#include "core/runup/RunUpSimulation.h"
#include "render/ConvergenceFigure.h"
#include "render/Png.h"

namespace rotorsim::app {

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// GridCircumferential and GridAxial refine the grids in one direction only (which of the
// two carries the grid's error).
enum class Refine { Grid, GridCircumferential, GridAxial, Time, Both };

RunUpSettings levelSettings(const RunUpSettings& base, int level, Refine refine) {
  RunUpSettings s = base;
  const int f = 1 << level;
  if (refine == Refine::Grid || refine == Refine::Both || refine == Refine::GridCircumferential) {
    s.innerCellsCircumferential *= f;
    s.outerCellsCircumferential *= f;
  }
  if (refine == Refine::Grid || refine == Refine::Both || refine == Refine::GridAxial) {
    s.innerCellsAxial *= f;
    s.outerCellsAxial *= f;
  }
  if (refine == Refine::Time || refine == Refine::Both) {
    const double f = std::pow(10.0, -level);
    s.relativeTolerance *= f;
    s.displacementTolerance *= f;
    if (level > 0) s.jacobianReuse = 1;
  }
  return s;
}

nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

struct LevelRun {
  RunUpSettings settings;
  std::string integrator;
  std::vector<WindowOutput> outputs;
  long steps = 0, rejected = 0, filmSolves = 0, newton = 0;
  double wall = 0.0, meanStep = 0.0;
};

bool parseWindow(const std::string& text, double& t0, double& t1) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    const std::string l = text.substr(0, colon), r = text.substr(colon + 1);
    t0 = std::stod(l, &a);
    t1 = std::stod(r, &b);
    return a == l.size() && b == r.size() && std::isfinite(t0) && std::isfinite(t1);
  } catch (const std::exception&) {
    return false;
  }
}

struct Options {
  std::string config, from, model, window, refine = "both", out = "converge";
  int levels = 3, threads = 0;
  bool quiet = false;
};

int runConverge(const Options& o) {
  // --- input --------------------------------------------------------------------------
  double t0 = 0.0, t1 = 0.0;
  if (!parseWindow(o.window, t0, t1) || !(t1 > t0))
    throw InputError(fmt::format("converge: --window = {}: must be T0:T1 in seconds with T1 > T0", o.window));
  if (o.levels < 2 || o.levels > 5)
    throw InputError(fmt::format("converge: --levels = {}: must be in [2, 5]", o.levels));
  Refine refine;
  if (o.refine == "grid") refine = Refine::Grid;
  else if (o.refine == "grid-circumferential") refine = Refine::GridCircumferential;
  else if (o.refine == "grid-axial") refine = Refine::GridAxial;
  else if (o.refine == "time") refine = Refine::Time;
  else if (o.refine == "both") refine = Refine::Both;
  else
    throw InputError(fmt::format(
        "converge: --refine = {}: must be one of grid, grid-circumferential, grid-axial, time, both", o.refine));
  if (o.threads < 0 || o.threads > 64)
    throw InputError(fmt::format("converge: --threads = {}: must be in [0, 64] (0: runup.film_threads of the config)", o.threads));
  if (!o.from.empty() && !o.config.empty())
    throw InputError(fmt::format("converge: --from {} with the config {}: give one (a recorded run keeps its own config)",
                                 o.from, o.config));
  std::optional<RunData> recorded;
  std::string runFile;
  if (!o.from.empty()) {
    runFile = std::filesystem::is_directory(o.from) ? (std::filesystem::path(o.from) / "run.h5").string() : o.from;
    recorded = readRunFile(runFile);
  }
  RotorConfig config = recorded ? configOfRecordedRun(runFile, *recorded)
                       : o.config.empty() ? defaultRotorConfig() : readRotorConfig(o.config);
  if (!o.model.empty()) {
    CavitationModel m;
    if (!parseCavitationModel(o.model, m))
      throw InputError(fmt::format("converge: --model = {}: must be one of two-phase, half-sommerfeld, elrod, short-bearing", o.model));
    config.runUp.model = m;
  }
  const RunUpSettings base = config.runUp;
  const TemperatureTable table = temperatureTableFor(config);
  WorkerPool pool((o.threads > 0 ? o.threads : base.resolvedFilmThreads()) - 1);
  const RotorModel rotor = buildModel(config);
  const RunUpProfile profile = runUpProfileFor(config);
  auto first = std::make_unique<RunUpSimulation>(rotor, config.runUp, profile, table, &pool);
  const double start = first->startTime(), end = first->endTime();
  if (t0 < start - 1e-12 || t1 > end + 1e-12)
    throw InputError(fmt::format("converge: --window = {}: must lie within the run-up, [{}, {}] s", o.window, start, end));
  const double fs = base.sampleRate;
  const long samples = std::lround((t1 - t0) * fs);
  if (samples < 16)
    throw InputError(fmt::format("converge: --window = {}: {} samples at {} Hz; needs at least 16 (T1 - T0 >= {} s)",
                                 o.window, samples, fs, 16 / fs));
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec || !std::filesystem::is_directory(o.out))
    throw InputError(fmt::format("converge: --out = {}: cannot create this folder", o.out));
  const std::string model = cavitationModelName(base.model);

  // --- the state at T0: recorded, or the run-up to T0 once --------------------------------
  const auto wall0 = Clock::now();
  auto last = wall0;
  std::vector<double> y0;
  if (recorded) {
    const RunTimeseries& series = recorded->series;
    std::size_t k = 0;
    for (std::size_t i = 1; i < series.samples; ++i)
      if (std::fabs(series.time[i] - t0) < std::fabs(series.time[k] - t0)) k = i;
    if (series.samples == 0 || std::fabs(series.time[k] - t0) > 1e-3 / fs)
      throw InputError(fmt::format(
          "converge: --window = {}: T0 must be one of {}'s sample instants (every {:g} s, {} to {} s); nearest: {} s",
          o.window, runFile, 1 / fs, series.samples ? series.time.front() : 0.0,
          series.samples ? series.time.back() : 0.0, series.samples ? series.time[k] : 0.0));
    const RecordedState r = stateFromRecord(*first, series, k);
    y0 = r.y;
    if (!o.quiet)
      std::fprintf(stderr, "rotorsim converge: %s, %s model: the state recorded at T0 = %.4f s (shaft rebuilt to %.1e)\n",
                   runFile.c_str(), model.c_str(), r.time, r.shaftResidual);
  } else {
    if (!o.quiet)
      std::fprintf(stderr, "rotorsim converge: %s, %s model: run-up to T0 = %.4f s at the config's numerics ...\n",
                   config.source.c_str(), model.c_str(), t0);
    first->start();
    for (double t = start; t < t0 - 1e-12;) {
      t = std::min(t0, t + 0.01);
      first->advanceTo(t);
      if (!o.quiet && seconds(last, Clock::now()) >= 5.0) {
        last = Clock::now();
        std::fprintf(stderr, "rotorsim converge: run-up t = %.4f / %.4f s, %.0f s wall\n", t, t0, seconds(wall0, last));
      }
    }
    y0 = first->state();
  }
  const double runUpWall = seconds(wall0, Clock::now());
  if (!o.quiet) std::fprintf(stderr, "rotorsim converge: at T0 after %.1f s wall\n", runUpWall);
  first.reset();

  // --- the window on each level -----------------------------------------------------------
  std::vector<LevelRun> runs;
  RunLayout layout;
  for (int k = 0; k < o.levels; ++k) {
    LevelRun lr;
    lr.settings = levelSettings(base, k, refine);
    RunUpSimulation sim(rotor, lr.settings, profile, table, &pool);
    layout = sim.layout();
    lr.integrator = sim.integratorName();
    if (!o.quiet)
      std::fprintf(stderr, "rotorsim converge: level %d/%d: grids %dx%d / %dx%d, rtol %.0e, displacement tol %.0e m, Jacobian every %d steps ...\n",
                   k + 1, o.levels, lr.settings.innerCellsCircumferential, lr.settings.innerCellsAxial,
                   lr.settings.outerCellsCircumferential, lr.settings.outerCellsAxial, lr.settings.relativeTolerance,
                   lr.settings.displacementTolerance, lr.settings.resolvedJacobianReuse());
    const auto w0 = Clock::now();
    last = w0;
    sim.startAt(t0, y0);
    const long solves0 = sim.system().filmSolves(), newton0 = sim.system().newtonIterations();
    std::vector<RunSample> window;
    RunSample s = RunSample::sizedFor(layout);
    for (long i = 1; i <= samples; ++i) {
      const double t = t0 + double(i) / fs;
      try {
        sim.advanceTo(t);
      } catch (const IntegrationError& e) {
        throw std::runtime_error(fmt::format("converge: level {} failed at t = {:.6f} s: {}", k + 1, sim.time(), e.what()));
      }
      sim.fillSample(s);
      window.push_back(s);
      if (!o.quiet && seconds(last, Clock::now()) >= 5.0) {
        last = Clock::now();
        const double done = double(i) / double(samples);
        std::fprintf(stderr, "rotorsim converge: level %d/%d: t = %.4f s (%.0f %%), %ld steps, ETA %.0f s\n", k + 1,
                     o.levels, t, 100 * done, sim.statistics().steps, seconds(w0, last) * (1 - done) / done);
      }
    }
    lr.wall = seconds(w0, Clock::now());
    lr.steps = sim.statistics().steps;
    lr.rejected = sim.statistics().rejectedSteps;
    lr.filmSolves = sim.system().filmSolves() - solves0;
    lr.newton = sim.system().newtonIterations() - newton0;
    lr.meanStep = lr.steps > 0 ? (t1 - t0) / double(lr.steps) : 0.0;
    lr.outputs = windowOutputs(layout, window);
    if (!o.quiet)
      std::fprintf(stderr, "rotorsim converge: level %d/%d done in %.1f s wall, %ld steps (%ld rejected), %ld film solves\n",
                   k + 1, o.levels, lr.wall, lr.steps, lr.rejected, lr.filmSolves);
    runs.push_back(std::move(lr));
  }

  // --- convergence per output --------------------------------------------------------------
  // Representative steps, coarsest first. The time levels' mean steps must shrink; if the
  // error control did not refine them, the nominal ratio of the tolerances' square root
  // (ROS2's step ~ tol^(1/2)) stands in, and the JSON says so.
  std::vector<double> h(o.levels);
  std::string stepSource = refine == Refine::Time ? "mean accepted step" : "grid spacing, ratio 2";
  for (int k = 0; k < o.levels; ++k) h[k] = refine == Refine::Time ? runs[k].meanStep : std::pow(2.0, -k);
  if (refine == Refine::Time)
    for (int k = 1; k < o.levels; ++k)
      if (!(h[k] < h[k - 1])) {
        for (int j = 0; j < o.levels; ++j) h[j] = std::pow(10.0, -0.5 * j);
        stepSource = "nominal ratio sqrt(10) (the mean steps did not decrease)";
        break;
      }
  // Two levels: the order is assumed, 1 in time and grid. Not the integrators' formal orders:
  // what was observed over three levels in time is 0.3-1.2 (the films' history and their
  // coupling to the stages are first order, docs/convergence.md), and the two-phase
  // solver's loads converge in the grid at order 1-2.
  const double assumedOrder = 1.0;

  nlohmann::json j;
  j["window_s"] = {t0, t1};
  j["refine"] = o.refine;
  j["model"] = model;
  j["config"] = config.source;
  if (recorded) {
    j["from"] = runFile;
    j["start"] = "the state recorded in the run at T0, every level from it with its films stationary there";
  } else {
    j["start"] = "run-up to T0 at level 1's numerics, then every level from that state with its films stationary there";
  }
  j["step_ratio_from"] = stepSource;
  j["runup_to_t0_wall_time_s"] = runUpWall;
  for (int k = 0; k < o.levels; ++k) {
    const LevelRun& r = runs[k];
    nlohmann::json l = runNumericsJson(r.settings, r.integrator.c_str());
    l["representative_step"] = h[k];
    l["mean_step_s"] = r.meanStep;
    l["steps"] = r.steps;
    l["rejected_steps"] = r.rejected;
    l["film_solves"] = r.filmSolves;
    l["film_solves_per_step"] = r.steps > 0 ? double(r.filmSolves) / double(r.steps) : 0.0;
    l["newton_iterations_per_film_solve"] = r.filmSolves > 0 ? double(r.newton) / double(r.filmSolves) : 0.0;
    l["wall_time_s"] = r.wall;
    j["levels"].push_back(l);
  }
  std::vector<ConvergencePanel> panels;
  std::ostringstream report;
  report << fmt::format("{:<26} {:>5}", "output", "unit");
  for (int k = 0; k < o.levels; ++k) report << fmt::format(" {:>12}", fmt::format("level {}", k + 1));
  report << fmt::format(" {:>7} {:>12} {:>8}\n", "order", "extrapolated", "GCI [%]");
  const std::size_t nOut = runs[0].outputs.size();
  for (std::size_t q = 0; q < nOut; ++q) {
    std::vector<double> v(o.levels);
    for (int k = 0; k < o.levels; ++k) v[k] = runs[k].outputs[q].value;
    const GridConvergence g = gridConvergenceIndex(h, v, assumedOrder);
    const WindowOutput& w = runs[0].outputs[q];
    nlohmann::json out;
    out["unit"] = w.unit;
    out["values"] = v;
    out["observed_order"] = numberOrNull(g.observedOrder);
    out["extrapolated"] = numberOrNull(g.extrapolated);
    out["gci"] = numberOrNull(g.gci);
    out["safety_factor"] = g.safetyFactor;
    out["oscillatory"] = g.oscillatory;
    j["outputs"][w.name] = out;
    panels.push_back({w.name, w.unit, v, g.extrapolated});
    report << fmt::format("{:<26} {:>5}", w.name, w.unit);
    for (double x : v) report << fmt::format(" {:>12.6g}", x);
    auto num = [](double x, const char* f) { return std::isfinite(x) ? fmt::format(fmt::runtime(f), x) : std::string("-"); };
    report << fmt::format(" {:>7} {:>12} {:>8}{}\n", num(g.observedOrder, "{:.2f}"), num(g.extrapolated, "{:.6g}"),
                         num(100 * g.gci, "{:.2f}"), g.oscillatory ? " osc" : "");
  }
  const std::filesystem::path dir(o.out);
  std::ofstream(dir / "converge.json") << j.dump(2) << "\n";
  std::fputs(report.str().c_str(), stdout);
  for (int k = 0; k < o.levels; ++k)
    std::printf("level %d: %ld steps, mean step %.3g s, %.1f film solves per step, %.2f Newton iterations per solve, %.1f s wall\n",
                k + 1, runs[k].steps, runs[k].meanStep,
                runs[k].steps > 0 ? double(runs[k].filmSolves) / double(runs[k].steps) : 0.0,
                runs[k].filmSolves > 0 ? double(runs[k].newton) / double(runs[k].filmSolves) : 0.0, runs[k].wall);
  if (!recorded) std::printf("run-up to T0: %.1f s wall\n", runUpWall);

  Renderer renderer;
  const std::string title = fmt::format("{}: window {}-{} s, refine {}, {} levels", model, t0, t1, o.refine, o.levels);
  const Figure fig = renderConvergenceFigure(renderer, panels, title);
  writePng((dir / "converge.png").string(), fig.image, fig.metadata);
  if (!o.quiet)
    std::fprintf(stderr, "rotorsim converge: wrote %s, %s\n", (dir / "converge.json").c_str(), (dir / "converge.png").c_str());
  return 0;
}

}  // namespace

void registerConvergeCommand(CLI::App& app, CommandAction& run) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "converge",
      "Convergence of a run-up window: runs up to T0 once (or takes the state at T0 from a recorded run, --from), then [T0, T1] on 2-5 refined numerical levels; per output "
      "the value per level, observed order, Richardson extrapolation and Roache's GCI (DIR/converge.json, "
      "DIR/converge.png, a table on stdout)");
  c->add_option("config", o->config, "Rotor config (TOML); default: the built-in paper rotor");
  c->add_option("--from", o->from, "A recorded run (its folder or run.h5): the window starts from its state at T0, "
                                   "a sample instant, with the run's own config instead of a run-up to T0");
  c->add_option("--model", o->model, "Cavitation model: two-phase, half-sommerfeld, elrod or short-bearing "
                                     "(default: the config's [runup] model)");
  c->add_option("--window", o->window, "Time window T0:T1 [s] of the run-up, e.g. 0.85:0.90")->required();
  c->add_option("--levels", o->levels, "Numerical levels, the config's numerics first [-], 2-5")->capture_default_str();
  c->add_option("--refine", o->refine,
                "What each level refines: grid (films' grids x2 per direction), grid-circumferential or "
                "grid-axial (x2 in that direction only), time (tolerances /10, Jacobian every step above level 1) "
                "or both")
      ->capture_default_str();
  c->add_option("--out", o->out, "Output folder")->capture_default_str();
  c->add_option("--threads", o->threads, "Threads for the films of the bearings [-] (default: runup.film_threads, automatic: 1 with short-bearing films, else 2)");
  c->add_flag("--quiet", o->quiet, "No progress lines on stderr");
  c->callback([o, &run] { run = [o] { return runConverge(*o); }; });
}

}  // namespace rotorsim::app
