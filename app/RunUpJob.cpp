#include "app/RunUpJob.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/FolderLock.h"
#include "app/RunNumerics.h"
#include "app/RunUpVideo.h"
#include "app/WorkerPool.h"
#include "core/InputError.h"
#include "core/config/RotorConfig.h"
#include "core/io/CsvTimeseries.h"
#include "core/io/RunFile.h"
#include "core/io/RunFileError.h"

namespace rotorsim::app {

namespace {

std::atomic<bool> stopRequested{false};
// The signal that asked the run to stop: SIGINT (Ctrl-C), or SIGTERM (what `timeout`, `kill`
// and a batch scheduler at the end of a job's time send first); 0 for requestStop().
std::atomic<int> stopSignal{0};
extern "C" void onRunStopSignal(int signal) {
  stopSignal.store(signal);
  stopRequested.store(true);
}

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// timeseries.csv from the finished (or stopped) run file: one code path for fresh and
// resumed runs, the same values as run.h5.
void writeTimeseriesCsv(const std::string& runFile, const std::string& csvPath) {
  const RunData run = readRunFile(runFile);
  std::vector<std::string> main;
  for (const std::string& n : run.layout.dofNames) {
    const bool translation = n.size() > 2 && (n.ends_with(".x") || n.ends_with(".y"));
    if (translation && !n.starts_with("n")) main.push_back(n);
  }
  TimeseriesCsvWriter csv(csvPath, run.layout, main);
  RunSample s = RunSample::sizedFor(run.layout);
  for (std::size_t k = 0; k < run.series.samples; ++k) {
    sampleAt(run.series, k, s);
    csv.append(s);
  }
  csv.flush();
}

// Where the folder can be written, or an InputError naming it.
void requireWritableFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string probe = (std::filesystem::path(dir) / ".rotorsim-write-test").string();
  std::ofstream f(probe);
  if (ec || !f) throw InputError(fmt::format("run: --out = {}: cannot create or write to this folder", dir));
  f.close();
  std::filesystem::remove(probe, ec);
}

// The trailer `run` appends to the config text it stores in run.h5 (/meta/config_toml): where
// the config came from (a relative temperature table is found from there) and the model.
constexpr const char* kTrailerConfig = "\n# rotorsim run: config = ";
constexpr const char* kTrailerModel = "\n# rotorsim run: model = ";

std::string configTrailer(const RotorConfig& config, const std::string& model, double tEnd) {
  return fmt::format("{}{}{}\"{}\", simulated until t = {} s\n", kTrailerConfig, config.source, kTrailerModel, model,
                     tEnd);
}

// What a resumed run continues with: the config, model and field interval recorded in its
// run.h5, never the command line's. A different config or model given with --resume is bad
// input (the file's /meta would no longer describe its data); so is a damaged file (channels
// of different lengths: readRunFile names it).
RotorConfig recordedConfig(const RunJobOptions& o, const std::string& runFile, const RunData& run) {
  RotorConfig config = configOfRecordedRun(runFile, run);
  if (!o.config.empty() && readRotorConfig(o.config).text != config.text)
    throw InputError(fmt::format("run: --resume {}: {} is not the config this run was made with (run.h5 keeps "
                                 "its own: resume without a config)",
                                 o.out, o.config));
  const CavitationModel model = config.runUp.model;
  if (o.model && *o.model != model)
    throw InputError(fmt::format("run: --resume {} --model = {}: the run was made with the {} model (resume without "
                                 "--model)",
                                 o.out, cavitationModelName(*o.model), run.meta.model));
  if (o.fieldInterval && std::fabs(*o.fieldInterval - run.layout.fieldInterval) > 1e-12)
    throw InputError(fmt::format("run: --resume {} --fields-every = {:g}: the run records fields every {:g} ms "
                                 "(resume without --fields-every)",
                                 o.out, *o.fieldInterval * 1e3, run.layout.fieldInterval * 1e3));
  config.runUp.fieldInterval = run.layout.fieldInterval;
  return config;
}

struct FilmMinimum {
  double value = std::numeric_limits<double>::infinity(), time = 0.0, speed = 0.0;
};

}  // namespace

// The config a run file was made with (run.h5 keeps its own text in /meta, the source it came
// from after a trailer) and its model.
RotorConfig configOfRecordedRun(const std::string& runFile, const RunData& run) {
  const std::string& stored = run.meta.configToml;
  const std::size_t cut = std::min(stored.find(kTrailerConfig), stored.find(kTrailerModel));
  const std::string text = stored.substr(0, cut);
  std::string source = fmt::format("{} (recorded config)", runFile);
  if (const std::size_t at = stored.find(kTrailerConfig); at != std::string::npos) {
    const std::size_t from = at + std::strlen(kTrailerConfig);
    source = stored.substr(from, stored.find('\n', from) - from);
  }
  const RotorConfig builtIn = defaultRotorConfig();
  RotorConfig config = text == builtIn.text ? builtIn : parseRotorConfig(text, source);
  if (!parseCavitationModel(run.meta.model, config.runUp.model))
    throw InputError(fmt::format("{}: /meta model = \"{}\": not a cavitation model of this program", runFile,
                                 run.meta.model));
  return config;
}

void requestStop() { stopRequested.store(true); }
bool stopRequestedByUser() { return stopRequested.load(); }

RunJobResult runRunUpJob(const RunJobOptions& o) {
  // --- input ------------------------------------------------------------------------------
  const std::string runFile = (std::filesystem::path(o.out) / "run.h5").string();
  if (o.resume && o.startFrom) throw InputError("run: a branch from a checkpoint cannot also resume");
  if (o.resume && !std::filesystem::exists(runFile))
    throw InputError(fmt::format("run: --resume {}: no run.h5 in this folder to continue", o.out));
  // One writer per folder (app/FolderLock.h), taken before any file in it is opened: a second
  // run into it is refused and the first one is left alone (its run.h5 is not truncated). A
  // resume takes it before it reads the run it continues.
  std::optional<FolderLock> lock;
  std::optional<RunData> recorded;  // the run to continue
  if (o.resume) {
    requireWritableFolder(o.out);
    lock.emplace(o.out, "--resume");
    recorded = readRunFile(runFile);
  }
  RotorConfig config = o.resume ? recordedConfig(o, runFile, *recorded)
                       : o.config.empty() ? defaultRotorConfig() : readRotorConfig(o.config);
  if (o.model && !o.resume) config.runUp.model = *o.model;
  if (o.fieldInterval && !o.resume) {
    if (!(*o.fieldInterval > 0.0 && *o.fieldInterval <= kMaxRunUpDuration))
      throw InputError(fmt::format("run: --fields-every = {:g}: must be in (0, {:g}] [ms]", *o.fieldInterval * 1e3,
                                   kMaxRunUpDuration * 1e3));
    config.runUp.fieldInterval = *o.fieldInterval;
  }
  if (o.duration && !(*o.duration > 0.0 && *o.duration <= kMaxRunUpDuration))
    throw InputError(fmt::format("run: --duration = {:g}: must be > 0 and <= {:g} [s]", *o.duration, kMaxRunUpDuration));
  if (o.threads < 0 || o.threads > 64)
    throw InputError(fmt::format("run: --threads = {}: must be in [0, 64] (0: runup.film_threads of the config)", o.threads));
  if (!o.resume) {
    requireWritableFolder(o.out);
    lock.emplace(o.out, "--out");
  }
  const TemperatureTable table = temperatureTableFor(config);
  const int filmThreads = o.threads > 0 ? o.threads : config.runUp.resolvedFilmThreads();
  WorkerPool pool(filmThreads - 1);
  RunUpSimulation sim(buildModel(config), config.runUp, runUpProfileFor(config), table, &pool);
  const RunUpSettings& s = config.runUp;
  const double t0 = sim.startTime();
  const double tEnd = o.duration ? t0 + *o.duration : sim.endTime();
  // A speed table may span more than a duration_s would be allowed to: the sample count below
  // must fit a long.
  if (!(tEnd - t0 <= kMaxRunUpDuration))
    throw InputError(fmt::format("run: {}: the speed profile spans {:g} s: must be <= {:g} [s] (give --duration)",
                                 config.source, tEnd - t0, kMaxRunUpDuration));
  const long lastSample = std::lround(std::floor((tEnd - t0) * s.sampleRate + 1e-9));
  const long fieldEvery = std::max(1L, std::lround(s.fieldInterval * s.sampleRate));
  const long checkpointEvery = std::max(1L, std::lround(s.checkpointInterval * s.sampleRate));
  auto sampleTime = [&](long k) { return t0 + static_cast<double>(k) / s.sampleRate; };
  // A resume continues: it never drops recorded samples at the end.
  if (recorded && sampleTime(lastSample) < recorded->meta.stopTime - 0.5 / s.sampleRate)
    throw InputError(fmt::format("run: --resume {} --duration = {:g}: the run already holds samples to t = {:g} s; "
                                 "a resume does not shorten it (give a longer --duration, or none)",
                                 o.out, tEnd - t0, recorded->meta.stopTime));

  RunMeta meta;
  meta.programVersion = ROTORSIM_VERSION;
  meta.model = cavitationModelName(s.model);
  const nlohmann::json settings = runNumericsJson(s, sim.integratorName());
  meta.settingsJson = settings.dump();
  meta.configToml = config.text + configTrailer(config, meta.model, tEnd);
  if (o.startFrom)
    meta.configToml += fmt::format("# branched from the checkpoint at t = {} s of {}\n", o.startFrom->time, o.branchOf);

  // The video (before any file is written, so bad video options leave nothing behind).
  std::unique_ptr<RunUpVideo> video;
  if (o.video && o.video->wanted()) {
    if (o.resume)
      throw InputError("run: --resume with --video: make the video of a resumed run with `rotorsim render --input DIR --video`");
    video = std::make_unique<RunUpVideo>(*o.video, sim, t0, tEnd - t0, meta.model, o.videoRenderDelayMs);
  }

  // --- start or resume -----------------------------------------------------------------
  const auto wall0 = Clock::now();
  long k0 = 0;
  std::optional<RunFileWriter> writer;
  if (o.resume) {
    const CheckpointRead c = readCheckpoint(runFile);
    if (!c.found) throw InputError(fmt::format("run: --resume {}: run.h5 holds no checkpoint to continue from", o.out));
    sim.restore(c.checkpoint);
    writer.emplace(RunFileWriter::reopen(runFile, c.checkpoint.time));
    k0 = std::lround((c.checkpoint.time - t0) * s.sampleRate);
    if (o.progress) std::fprintf(stderr, "rotorsim run: resuming %s at t = %.4f s\n", runFile.c_str(), c.checkpoint.time);
  } else if (o.startFrom) {
    sim.restore(*o.startFrom);  // InputError if the checkpoint is not of this rotor
    writer.emplace(runFile, sim.layout(), meta);
    k0 = std::lround((o.startFrom->time - t0) * s.sampleRate);
    if (o.progress)
      std::fprintf(stderr, "rotorsim run: %s model from the checkpoint at t = %.4f s of %s\n", meta.model.c_str(),
                   o.startFrom->time, o.branchOf.c_str());
  } else {
    if (o.progress)
      std::fprintf(stderr, "rotorsim run: %s, %s model, %s, %.3f s simulated, static equilibrium at %.0f Hz ...\n",
                   config.source.c_str(), meta.model.c_str(), sim.integratorName(), tEnd - t0,
                   sim.system().profile().speed(t0) / (2 * M_PI));
    sim.start();
    writer.emplace(runFile, sim.layout(), meta);
  }
  const RunLayout& layout = sim.layout();
  RunSample sample = RunSample::sizedFor(layout);
  const int films = sim.system().filmCount();
  std::vector<FilmMinimum> fMin(films);

  auto record = [&](long k) {
    sim.fillSample(sample);
    writer->appendSample(sample);
    for (int f = 0; f < films; ++f)
      if (sample.minFraction[f] < fMin[f].value) fMin[f] = {sample.minFraction[f], sample.time, sample.rotorSpeed};
    if (k % fieldEvery == 0)
      for (int f = 0; f < films; ++f) {
        const FilmResult& r = sim.filmFields(f);
        writer->appendFields(f, sample.time, r.pressure, r.fraction, r.gap, f + 1 == films);  // one flush per instant
      }
    if (k % checkpointEvery == 0 && k > 0) {
      sim.markCheckpointInstant();
      writer->writeCheckpoint(sim.checkpoint());
    }
    if (video) video->onSample(sim, sample);
    if (o.onSample) o.onSample(sim, sample, k);
  };
  if (!o.resume && !o.startFrom) record(0);

  // --- integrate sample by sample ------------------------------------------------------
  stopRequested.store(false);
  stopSignal.store(0);
  auto previous = std::signal(SIGINT, onRunStopSignal);
  auto previousTerm = std::signal(SIGTERM, onRunStopSignal);
  std::string status = "complete";
  int exitCode = 0;
  auto lastProgress = Clock::now();
  const long steps0 = sim.statistics().steps;
  const long filmSolves0 = sim.system().filmSolves();  // counted from the checkpoint on a resume
  const long newton0 = sim.system().newtonIterations();
  long k = k0;
  double lastGood = sampleTime(k0);  // the last sample written
  try {
    for (k = k0 + 1; k <= lastSample; ++k) {
      if (stopRequested.load()) {
        const bool term = stopSignal.load() == SIGTERM;
        status = fmt::format("interrupted: stopped by {} at t = {:.6f} s", term ? "SIGTERM" : "the user (Ctrl-C)", sim.time());
        exitCode = term ? 143 : 130;  // 128 + the signal, as a shell reports it
        break;
      }
      if (o.stopRequest) {
        if (std::string why = o.stopRequest(); !why.empty()) {
          status = fmt::format("interrupted: {} at t = {:.6f} s", why, sim.time());
          exitCode = 130;
          break;
        }
      }
      sim.advanceTo(sampleTime(k));
      record(k);
      lastGood = sampleTime(k);
      const auto now = Clock::now();
      if (o.progress && seconds(lastProgress, now) >= 5.0) {
        lastProgress = now;
        const double done = sim.time() - t0, wall = seconds(wall0, now);
        const double rate = static_cast<double>(sim.statistics().steps - steps0) / std::max(wall, 1e-9);
        const double simRate = (sim.time() - sampleTime(k0)) / std::max(wall, 1e-9);
        std::fprintf(stderr, "rotorsim run: t = %.4f / %.4f s, rotor %.0f Hz, %.0f steps/s, ETA %.0f s%s%s\n", done,
                     tEnd - t0, sample.rotorSpeed, rate, (tEnd - sim.time()) / std::max(simRate, 1e-12),
                     video ? " | " : "", video ? video->progress().c_str() : "");
      }
    }
  } catch (const IntegrationError& e) {
    status = fmt::format("failed: {} (last good sample t = {:.6f} s)", e.what(), lastGood);
    exitCode = 1;
  } catch (const InputError& e) {
    status = fmt::format("failed: {} (last good sample t = {:.6f} s)", e.what(), lastGood);
    exitCode = 1;
  } catch (const RunFileError& e) {
    // run.h5 stays valid up to its last flush; what follows is written as far as it goes.
    status = e.systemError == ENOSPC
                 ? fmt::format("failed: disk full at t = {:.6f} s (run.h5 holds the samples flushed before)", sim.time())
                 : fmt::format("failed: cannot write run.h5 at t = {:.6f} s: {}", sim.time(), e.what());
    exitCode = 1;
  }
  std::signal(SIGINT, previous);
  std::signal(SIGTERM, previousTerm);
  std::string videoNote;
  if (video) {
    // The frames so far are a playable file whatever happened.
    try {
      if (exitCode == 0) video->finish();
      else video->abort(status);
    } catch (const std::exception& e) {
      videoNote = fmt::format(" (video stopped: {})", e.what());
    }
    videoNote = fmt::format("; video {} with {} of {} frames{}", video->target(), video->framesDone(),
                            video->framesTotal(), videoNote);
  }
  std::string fileNote;  // what could not be written after a write failure
  try {
    writer->finish(status, lastGood);
  } catch (const RunFileError&) {
    fileNote = "; run.h5 keeps status \"interrupted\" (its status could not be written)";
  }
  writer.reset();  // closes run.h5
  const double wall = seconds(wall0, Clock::now());

  // --- timeseries.csv and summary.json ---------------------------------------------------
  const std::string csvPath = (std::filesystem::path(o.out) / "timeseries.csv").string();
  try {
    writeTimeseriesCsv(runFile, csvPath);
  } catch (const std::exception&) {
    if (exitCode == 0) throw;  // not after a write failure: a real error
    fileNote += "; timeseries.csv not written";
  }
  const IntegratorStatistics& st = sim.statistics();
  nlohmann::json j;
  j["status"] = status;
  j["model"] = meta.model;
  j["config"] = config.source;
  j["integrator"] = sim.integratorName();
  j["simulated_s"] = {{"from", t0}, {"to", lastGood}};
  j["wall_time_s"] = wall;
  j["steps"] = st.steps;
  j["rejected_steps"] = st.rejectedSteps;
  j["rhs_evaluations"] = st.rhsEvaluations;
  j["jacobian_evaluations"] = st.jacobianEvaluations;
  const long filmSolves = sim.system().filmSolves() - filmSolves0;
  j["failed_rhs"] = st.failedRhs;
  j["film_solves"] = filmSolves;
  j["film_solves_per_step"] = st.steps > 0 ? double(filmSolves) / double(st.steps) : 0.0;
  const long newton = sim.system().newtonIterations() - newton0;
  j["newton_iterations"] = newton;
  j["newton_iterations_per_film_solve"] = filmSolves > 0 ? double(newton) / double(filmSolves) : 0.0;
  j["settings"] = settings;
  j["film_threads"] = filmThreads;
  j["film_time_share"] = wall > 0 ? pool.busySeconds() / wall : 0.0;
  j["shaft_coordinates"] = {{"full_dof", sim.model().dofCount}, {"reduced", sim.reduced().size()},
                            {"interior_modes", sim.reduced().modeCount}};
  j["contact_onsets"] = sim.system().contactOnsets();
  j["non_converged_accepted_film_solves"] = sim.system().nonConvergedAccepted();
  for (int f = 0; f < films; ++f)
    j["films"][layout.filmNames[f]] = {{"lubricant_fraction_min", fMin[f].value},
                                       {"at_time_s", fMin[f].time},
                                       {"at_speed_Hz", fMin[f].speed}};
  j["files"] = {runFile, csvPath};
  if (o.resume) j["resumed"] = true;
  if (!o.branchOf.empty())  // time_s: the checkpoint it continued from, 0 when it restarted from the start
    j["branched_from"] = {{"run", o.branchOf}, {"time_s", o.startFrom ? o.startFrom->time : 0.0}};
  if (video) j["video"] = {{"file", video->target()}, {"frames", video->framesDone()}, {"frames_planned", video->framesTotal()}};
  {
    std::ofstream summary(std::filesystem::path(o.out) / "summary.json");
    summary << j.dump(2) << "\n";
    summary.flush();
    if (!summary) fileNote += "; summary.json not written";
  }
  if (exitCode == 1 && !o.progress)  // a failure is said even with --quiet: one line
    std::fprintf(stderr, "rotorsim run: %s%s\n", status.c_str(), fileNote.c_str());
  if (o.progress)
    std::fprintf(stderr, "rotorsim run: %s after %.1f s wall, %ld steps (%ld rejected), %.1f film solves per step; wrote %s, %s, %s%s\n",
                 status.c_str(), wall, st.steps, st.rejectedSteps,
                 st.steps > 0 ? double(filmSolves) / double(st.steps) : 0.0, runFile.c_str(),
                 csvPath.c_str(), (std::filesystem::path(o.out) / "summary.json").c_str(), (videoNote + fileNote).c_str());
  return {status, exitCode, runFile};
}

}  // namespace rotorsim::app
