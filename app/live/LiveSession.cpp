#include "app/live/LiveSession.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <regex>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/RunUpJob.h"
#include "app/RunUpVideo.h"
#include "app/live/FrameFlow.h"
#include "app/live/LiveAccess.h"
#include "app/live/LiveFrame.h"
#include "app/live/LiveInput.h"
#include "app/live/LivePage.h"
#include "app/live/LivePanel.h"
#include "app/live/LiveParameters.h"
#include "app/live/LiveProtocol.h"
#include "app/live/LiveReadout.h"
#include "app/live/LiveServer.h"
#include "app/live/LiveTimeline.h"
#include "app/live/SurfaceCameraControl.h"
#include "core/InputError.h"
#include "core/config/RotorConfig.h"
#include "core/io/RunFile.h"
#include "render/CpuMeter.h"
#include "render/DashboardBuilder.h"
#include "render/DashboardFigure.h"
#include "render/FieldFigure.h"
#include "render/Jpeg.h"
#include "render/PlotFigures.h"
#include "render/Png.h"
#include "render/Renderer.h"
#include "render/RunFigureData.h"
#include "render/RunUpFigures.h"
#include "render/ThreeDFigures.h"
#include "render/video/VideoEncoder.h"
#include "render/video/VideoFrame.h"

namespace rotorsim::app {

namespace {

using Clock = std::chrono::steady_clock;
using json = nlohmann::json;

std::atomic<bool> interrupted{false};
extern "C" void onLiveSigint(int) { interrupted.store(true); }

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr double kFramePeriod = 1.0 / 30.0;  // [s]: the render thread's fastest pace
// While the run-up computes and nobody touches the page, frames come at 24 per second: above
// the 20 the page needs to look fluid, and the render thread's share of the two cores that
// the 30 would take more goes to the simulation instead.
constexpr double kRunningFramePeriod = 1.0 / 24.0;  // [s]
constexpr JpegQuality kFastJpeg{80, false}, kSharpJpeg{95, true};

// The frame's wire format (LivePage.cpp): header length, JSON header, JPEG.
std::string frameMessage(const json& header, const std::string& jpeg) {
  const std::string h = header.dump();
  std::string m(4, '\0');
  const std::uint32_t n = std::uint32_t(h.size());
  for (int k = 0; k < 4; ++k) m[k] = char((n >> (8 * k)) & 0xff);
  m += h;
  m += jpeg;
  return m;
}

class Session {
 public:
  explicit Session(const LiveOptions& o) : o_(o) {
    config_ = o.config.empty() ? defaultRotorConfig() : readRotorConfig(o.config);
    if (o.model) config_.runUp.model = *o.model;
    model_ = nextModel_ = cavitationModelName(config_.runUp.model);
    baseToml_ = config_.text;
    running_ = next_ = parametersOf(config_);
    if (o.duration && !(*o.duration > 0.0 && std::isfinite(*o.duration)))
      throw InputError(fmt::format("live: --duration = {}: must be > 0 [s]", *o.duration));
    if (o.threads < 0 || o.threads > 64) throw InputError(fmt::format("live: --threads = {}: must be in [0, 64] (0: runup.film_threads of the config)", o.threads));
    width_ = o.width;
    height_ = o.height;
    if (!o.replay.empty()) {
      replayFile_ = (std::filesystem::path(o.replay) / "run.h5").string();
      if (!std::filesystem::exists(replayFile_))
        throw InputError(fmt::format("live: --replay {}: no run.h5 in this folder", o.replay));
      replay_ = readRunFile(replayFile_);  // InputError for a file that is not a run
      if (replay_.series.samples < 2) throw InputError(fmt::format("live: --replay {}: fewer than two samples", o.replay));
      model_ = nextModel_ = replay_.meta.model;
      runDir_ = o.replay;
      filmNames_ = replay_.layout.filmNames;
      // The replayed run's own configuration is what a restart changes.
      baseToml_ = replay_.meta.configToml;
      try {
        running_ = next_ = parametersOf(parseRotorConfig(baseToml_, o.replay + "/run.h5 config"));
      } catch (const InputError&) {
        running_ = next_ = {};  // a run file whose config this version no longer reads: nothing to change
      }
      pace_ = (replay_.series.time.back() - replay_.series.time.front()) / 20.0;  // the whole run in 20 s
    }
    LiveServerOptions so;
    so.bind = o.bind;
    so.port = o.port;
    so.token = token_ = makeAccessToken();
    LiveServerHandlers h;
    h.page = [] { return livePageHtml(); };
    h.state = [this] { return stateJson(); };
    h.command = [this](const std::string& body) { return command(body); };
    h.viewerMessage = [this](int, const ClientMessage& m) { viewerMessage(m); };
    server_ = std::make_unique<LiveServer>(so, std::move(h));
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec || !std::filesystem::is_directory(o.out))
      throw InputError(fmt::format("live: --out = {}: cannot create this folder", o.out));
  }

  int run() {
    const std::string host = o_.bind == "0.0.0.0" || o_.bind == "::" ? "127.0.0.1" : o_.bind;
    if (o_.bindGiven && o_.bind != "127.0.0.1")
      std::fprintf(stderr, "rotorsim live: warning: listening on %s, not only this machine: anyone who can reach "
                           "port %d and has the token controls the session\n", o_.bind.c_str(), server_->port());
    std::printf("rotorsim live: open http://%s:%d/?token=%s\n", host.c_str(), server_->port(), token_.c_str());
    std::fflush(stdout);
    interrupted.store(false);
    auto previous = std::signal(SIGINT, onLiveSigint);
    // llvmpipe rasterises on LP_NUM_THREADS threads (default: one per core) beside the film
    // threads of the simulation; left to itself it competes with them for the cores. Unless
    // the user chose, it gets the cores the simulation leaves, at least one: measured on the
    // 2-core machine (README, speed), one thread gave the run-up 15 % more simulated time per
    // wall second at the same frame rate as two.
    if (!std::getenv("LP_NUM_THREADS")) {
      const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
      setenv("LP_NUM_THREADS", std::to_string(std::max(1, cores - o_.threads)).c_str(), 0);
    }
    std::thread render([this] { renderLoop(); });
    startJob(std::nullopt);
    bool userQuit = false;
    for (;;) {
      std::unique_lock lock(mutex_);
      changed_.wait_for(lock, std::chrono::milliseconds(100));
      if (interrupted.load() || ctrlC_) break;
      if (quit_) {
        userQuit = true;
        break;
      }
      if (restartRequested_) {
        lock.unlock();
        restart();
      }
    }
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
      if (stopReason_.empty()) stopReason_ = userQuit ? "stopped from the page (Quit)" : "stopped by the user (Ctrl-C)";
    }
    changed_.notify_all();
    if (job_.joinable()) job_.join();
    renderStop_ = true;
    render.join();
    std::signal(SIGINT, previous);
    server_.reset();
    if (!o_.quiet) std::fprintf(stderr, "rotorsim live: %s; runs in %s\n", status_.c_str(), o_.out.c_str());
    if (renderFailed_) return 3;
    return userQuit ? 0 : 130;
  }

 private:
  // ---------------------------------------------------------------- commands and state
  std::string stateJson() {
    std::lock_guard lock(mutex_);
    const auto [first, last] = timeline_.range();
    json j;
    j["time_s"] = time_;
    j["rotor_speed_Hz"] = rotorSpeed_;
    j["paused"] = paused_;
    j["pace"] = pace_;
    j["figure"] = videoFigureName(figure_);
    j["run_dir"] = runDir_;
    j["frames_sent"] = server_ ? server_->framesSent() : 0;
    j["viewers"] = server_ ? server_->viewers() : 0;
    j["shown_time_s"] = shownTime_;
    j["live"] = !seek_.has_value();
    j["first_time_s"] = first;
    j["last_time_s"] = last;
    j["keyframes"] = timeline_.size();
    j["model"] = model_;
    j["next_model"] = nextModel_;
    j["status"] = status_;
    j["finished"] = finished_;
    j["replay"] = !o_.replay.empty();
    j["recording"] = recording_;
    j["snapshots"] = snapshots_;
    j["videos"] = videos_;
    j["runs"] = runs_;
    j["frames_rendered"] = framesRendered_;
    j["frame_width"] = width_;
    j["frame_height"] = height_;
    j["message"] = message_;
    // Where a rendered frame's time goes, mean over the session [ms] (docs: README "speed").
    const long n = std::max(1L, costs_.frames.load());
    j["frame_ms"] = {{"scene", costs_.scene.load() / n * 1e3}, {"panel", costs_.panel.load() / n * 1e3},
                     {"draw", costs_.draw.load() / n * 1e3},   {"readback", costs_.readback.load() / n * 1e3},
                     {"jpeg_per_frame_sent", costs_.jpeg.load() / std::max(1L, long(server_ ? server_->framesSent() : 1)) * 1e3},
                     {"frames", costs_.frames.load()}, {"scene_reused", costs_.reused.load()},
                     {"regions_drawn", costs_.regionsDrawn.load()}, {"regions_reused", costs_.regionsReused.load()},
                     {"overlay_redrawn_px", costs_.overlayRedrawnPx.load() / n}};
    // The same parts in CPU time [ms per rendered frame]: the render thread's, and llvmpipe's
    // rasteriser threads' ("..._rasterisers"), which do most of the drawing while the render
    // thread waits; what the frames take from the simulation's cores.
    const auto& c = costs_.cpu;
    j["frame_cpu_ms"] = {{"layout", c.layout.load() / n * 1e3},
                         {"panel_build", c.panelBuild.load() / n * 1e3},
                         {"scene_draw", c.sceneDraw.load() / n * 1e3},
                         {"scene_draw_rasterisers", c.sceneRasterisers.load() / n * 1e3},
                         {"panel_draw", c.panelDraw.load() / n * 1e3},
                         {"panel_draw_rasterisers", c.panelRasterisers.load() / n * 1e3},
                         {"readback", c.readback.load() / n * 1e3},
                         {"readback_rasterisers", c.readbackRasterisers.load() / n * 1e3},
                         {"jpeg_per_frame_sent", c.jpeg.load() / std::max(1L, long(server_ ? server_->framesSent() : 1)) * 1e3},
                         {"frames", costs_.frames.load()}};
    // All CPU of the render thread and of the rasterisers since the session started [s].
    j["render_thread_s"] = {{"cpu", c.renderThread.load()}, {"rasterisers", c.rasterisers.load()}};
    // The simulation thread's own share of the session: what `run` does not do.
    j["simulation_thread_s"] = {{"publish", costs_.publish.load()}, {"publishes", costs_.publishes.load()},
                                {"samples", costs_.samples.load()}};
    j["film"] = film_ < int(filmNames_.size()) ? filmNames_[std::size_t(film_)] : "";
    j["films"] = filmNames_;
    j["camera"] = {{"azimuth_deg", camera_.azimuthDeg}, {"elevation_deg", camera_.elevationDeg}, {"zoom", camera_.zoom}};
    j["parameters"] = {{"running", parametersJson(running_)}, {"next", parametersJson(next_)}};
    j["readout"] = readout_;
    json w = json::object();
    for (const auto& [name, r] : widgets_) w[name] = {r.x, r.y, r.width, r.height};
    j["widgets"] = w;
    return j.dump(-1, ' ', false, json::error_handler_t::replace);
  }

  static json parametersJson(const LiveParameters& p) {
    json j = json::object();
    if (p.supplyPressureBar) j["supply_pressure_bar"] = *p.supplyPressureBar;
    if (p.supplyTemperatureK) j["supply_temperature_K"] = *p.supplyTemperatureK;
    if (p.unbalanceGmm) j["unbalance_g_mm"] = *p.unbalanceGmm;
    if (p.innerGrid) j["inner_grid"] = fmt::format("{}x{}", (*p.innerGrid)[0], (*p.innerGrid)[1]);
    if (p.outerGrid) j["outer_grid"] = fmt::format("{}x{}", (*p.outerGrid)[0], (*p.outerGrid)[1]);
    if (p.endSpeedHz) j["end_speed_Hz"] = *p.endSpeedHz;
    return j;
  }

  HttpReply command(const std::string& body) {
    const ParsedCommand p = parseLiveCommand(body);
    if (!p.command) return {400, "text/plain", "bad command: " + p.error + "\n"};
    std::string error;
    json ok = apply(*p.command, error);
    if (!error.empty()) return {400, "text/plain", "bad command: " + error + "\n"};
    ok["ok"] = true;
    return {200, "application/json", ok.dump(-1, ' ', false, json::error_handler_t::replace)};
  }

  // One path for the API and the panel: `error` says why nothing changed.
  json apply(const LiveCommand& c, std::string& error) {
    std::lock_guard lock(mutex_);
    json reply = json::object();
    switch (c.action) {
      case LiveAction::Pause: paused_ = true; break;
      case LiveAction::Resume:
        paused_ = false;
        stepsLeft_ = 0;
        paceAnchored_ = false;
        break;
      case LiveAction::Step:
        paused_ = true;
        stepsLeft_ += c.samples;
        break;
      case LiveAction::Seek:
        if (c.seekTime) {
          const auto [first, last] = timeline_.range();
          if (timeline_.size() == 0 || *c.seekTime < first - 1e-9 || *c.seekTime > last + 1e-9) {
            error = fmt::format("seek: time_s = {}: outside what is computed, [{}, {}] s", *c.seekTime, first, last);
            return reply;
          }
        }
        seek_ = c.seekTime;
        break;
      case LiveAction::Set:
        if (c.key == "model") nextModel_ = c.value;
        else if (c.key == "pace") pace_ = c.pace, paceAnchored_ = false;
        else if (c.key == "figure") parseVideoFigure(c.value, figure_);
        else if (c.key == "film") {
          const auto it = std::find(filmNames_.begin(), filmNames_.end(), c.value);
          if (it == filmNames_.end()) {
            std::string names;
            for (const std::string& n : filmNames_) names += (names.empty() ? "" : ", ") + n;
            error = fmt::format("set film = \"{}\": must be one of {}", c.value.substr(0, 32),
                                names.empty() ? "(no film yet)" : names);
            return reply;
          }
          film_ = int(it - filmNames_.begin());
          ++dataVersion_;
        } else {
          // A run parameter: the restart's config with it must pass the config reader.
          LiveParameters candidate = next_;
          mergeParameters(candidate, c.parameters);
          try {
            configWithParameters(baseToml_, candidate, "set " + c.key);
          } catch (const InputError& e) {
            // The config reader's line, without the line number of the generated text.
            error = std::regex_replace(std::string(e.what()), std::regex("^(set [a-zA-Z_]+):[0-9]+:"), "$1:");
            return reply;
          }
          next_ = candidate;
          reply["parameters"] = parametersJson(next_);
        }
        break;
      case LiveAction::Restart: {
        if (restartRequested_) {
          error = "restart: a restart is already under way";
          return reply;
        }
        restartRequested_ = true;
        reply["run_dir"] = nextRunDir();
        reply["model"] = nextModel_;
        break;
      }
      case LiveAction::Snapshot: {
        const std::string file =
            (std::filesystem::path(o_.out) / fmt::format("snapshot-{}.png", snapshots_.size() + pendingSnapshots_ + 1)).string();
        ++pendingSnapshots_;
        reply["file"] = file;
        break;
      }
      case LiveAction::Record:
        if (c.recordOn && (recording_ || recordWanted_)) {
          error = "record: already recording";
          return reply;
        }
        if (!c.recordOn && !recordWanted_) {
          error = "record: not recording";
          return reply;
        }
        recordWanted_ = c.recordOn;
        if (c.recordOn) reply["file"] = (std::filesystem::path(o_.out) / fmt::format("video-{}.mp4", videos_.size() + 1)).string();
        break;
      case LiveAction::Quit: quit_ = true; break;
    }
    ++stateVersion_;
    changed_.notify_all();
    return reply;
  }

  void viewerMessage(const ClientMessage& m) {
    std::lock_guard lock(inputMutex_);
    if (m.kind == ClientMessage::Kind::Size) {
      requestedWidth_ = m.width;
      requestedHeight_ = m.height;
    } else if (m.kind == ClientMessage::Kind::Input) {
      events_.push_back(m.input);
      if (events_.size() > InputMapper::kMaxQueued) events_.erase(events_.begin());
    }
    lastInput_ = Clock::now();
  }

  std::string nextRunDir() const { return (std::filesystem::path(o_.out) / fmt::format("run-{}", runs_.size() + 1)).string(); }

  // ---------------------------------------------------------------- the simulation thread
  void startJob(std::optional<RunCheckpoint> from) {
    if (!o_.replay.empty() && runs_.empty() && !from && !restartRequestedOnce_) {
      job_ = std::thread([this] { replayLoop(); });
      return;
    }
    std::string dir, branchOf;
    {
      std::lock_guard lock(mutex_);
      dir = nextRunDir();
      branchOf = runDir_;
      runs_.push_back(dir);
      runDir_ = dir;
      model_ = nextModel_;
      finished_ = false;
      stopReason_.clear();
      status_ = "running";
      ++stateVersion_;
    }
    job_ = std::thread([this, dir, branchOf, from = std::move(from)] {
      RunJobOptions j;
      j.config = configPath_.empty() ? o_.config : configPath_;
      CavitationModel m;
      parseCavitationModel(model_, m);
      j.model = m;
      j.duration = o_.duration;
      j.out = dir;
      j.threads = o_.threads;
      j.progress = !o_.quiet;
      // A restart is a branch of the run shown, from its checkpoint or (none yet) from the start.
      if (from) j.startFrom = &*from;
      j.branchOf = branchOf;
      j.stopRequest = [this] {
        std::lock_guard lock(mutex_);
        return stopReason_;
      };
      j.onSample = [this](const RunUpSimulation& sim, const RunSample& s, long k) { onSample(sim, s, k); };
      std::string status;
      int code = 1;
      try {
        const RunJobResult r = runRunUpJob(j);
        status = r.status;
        code = r.exitCode;
      } catch (const std::exception& e) {
        status = std::string("failed: ") + e.what();
      }
      std::lock_guard lock(mutex_);
      status_ = status;
      finished_ = true;
      if (code == 130 && stopReason_.empty()) ctrlC_ = true;  // the job's own SIGINT handler caught it
      ++stateVersion_;
      changed_.notify_all();
    });
  }

  void makeDashboard(const RunUpSimulation& sim) {
    const double t0 = sim.startTime();
    const double duration = o_.duration ? *o_.duration : sim.endTime() - t0;
    const DashboardSetup setup = plannedDashboardSetup(sim, t0, duration, model_);
    const double fs = setup.layout.sampleRate;
    dashboard_ = std::make_unique<DashboardBuilder>(setup, runDir_);
    {
      std::lock_guard lock(mutex_);
      filmNames_ = sim.layout().filmNames;
      film_ = std::min(film_, std::max(0, int(filmNames_.size()) - 1));
    }
    startHz_ = setup.startHz;
    endHz_ = setup.endHz;
    // A branch: the samples before its checkpoint, so its orbits and waterfall continue.
    for (const RunSample& s : history_) dashboard_->addSample(s);
    checkpointEvery_ = std::max(1L, std::lround(config_.runUp.checkpointInterval * fs));
  }

  // The dashboard's frame with every film's fields (`fields`, per film) and the orbits of each
  // film's bearing at the last sample.
  static std::shared_ptr<const LiveFrame> liveFrame(const DashboardBuilder& dashboard, const std::string& source,
                                                    const std::vector<FieldSnapshot>& fields) {
    auto frame = std::make_shared<LiveFrame>();
    static_cast<DashboardData&>(*frame) = dashboard.frame(fields.at(std::size_t(dashboard.film())));
    const RunData& record = dashboard.record();
    std::map<std::string, OrbitData> orbits;
    for (std::size_t f = 0; f < fields.size(); ++f) {
      FilmExample ex = filmFromSnapshot(record, source, int(f), fields[f]);
      frame->filmSpecs.push_back(std::move(ex.spec));
      frame->films.push_back(std::move(ex.result));
      const std::string& bearing = record.layout.filmGeometry[f].bearing;
      auto it = orbits.find(bearing);
      if (it == orbits.end()) {
        OrbitData o = orbitFromRun(record, source, bearing, frame->time, DashboardSetup{}.revolutions);
        o.title = bearing + " orbits / clearance";
        it = orbits.emplace(bearing, std::move(o)).first;
      }
      frame->orbits.push_back(it->second);
    }
    return frame;
  }

  void publish(const RunUpSimulation& sim, double time) {
    const auto t0 = Clock::now();
    fields_.resize(std::size_t(sim.system().filmCount()));
    for (std::size_t f = 0; f < fields_.size(); ++f) {
      const FilmResult& r = sim.filmFields(int(f));
      FieldSnapshot& s = fields_[f];
      s.time = time;
      s.cellsCircumferential = r.cellsCircumferential;
      s.cellsAxial = r.cellsAxial;
      s.pressure = r.pressure;
      s.fraction = r.fraction;
      s.gap = r.gap;
    }
    std::shared_ptr<const LiveFrame> frame = liveFrame(*dashboard_, runDir_, fields_);
    timeline_.offer(frame);
    std::lock_guard lock(mutex_);
    latest_ = std::move(frame);
    ++dataVersion_;
    lastPublish_ = Clock::now();
    costs_.add(costs_.publish, secondsSince(t0));
    costs_.publishes.fetch_add(1);
  }

  void onSample(const RunUpSimulation& sim, const RunSample& s, long k) {
    const auto t0 = Clock::now();
    if (!dashboard_) makeDashboard(sim);
    dashboard_->addSample(s);
    history_.push_back(s);
    if (k > 0 && k % checkpointEvery_ == 0) timeline_.addCheckpoint(sim.checkpoint());
    costs_.add(costs_.samples, secondsSince(t0));
    std::unique_lock lock(mutex_);
    time_ = s.time;
    rotorSpeed_ = s.rotorSpeed;
    if (stepsLeft_ > 0) --stepsLeft_;
    const bool willWait = paused_ && stepsLeft_ == 0;
    const bool due = secondsSince(lastPublish_) >= kFramePeriod || willWait || k == 0;
    if (due) {
      lock.unlock();
      publish(sim, s.time);
      lock.lock();
    }
    // Pause and single steps: the simulation waits for the user, never for a viewer.
    while (paused_ && stepsLeft_ == 0 && stopReason_.empty() && !quit_ && !stopRequestedByUser())
      changed_.wait_for(lock, std::chrono::milliseconds(100));
    // Pace: simulated time per wall second, measured from where the pace was set.
    if (pace_ > 0 && !paused_) {
      if (!paceAnchored_) {
        paceAnchored_ = true;
        paceWall_ = Clock::now();
        paceSim_ = s.time;
      }
      const auto target = paceWall_ + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>((s.time - paceSim_) / pace_));
      while (Clock::now() < target && pace_ > 0 && paceAnchored_ && !paused_ && stopReason_.empty() && !quit_)
        changed_.wait_until(lock, target);
    }
  }

  // --replay: the recorded run's keyframes, then a play head moving through them.
  void replayLoop() {
    try {
      replay();
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      status_ = std::string("replay failed: ") + e.what();
      finished_ = true;
      ++stateVersion_;
    }
  }

  void replay() {
    const RunTimeseries& ts = replay_.series;
    const DashboardSetup setup = recordedDashboardSetup(replay_);
    startHz_ = setup.startHz;
    endHz_ = setup.endHz;
    DashboardBuilder dashboard(setup, replayFile_);
    RunSample sample = RunSample::sizedFor(replay_.layout);
    const std::size_t films = replay_.layout.filmNames.size();
    std::vector<FieldSnapshot> fields(films);
    std::vector<std::size_t> fieldsIndex(films, std::size_t(-1));
    const std::size_t stride = std::max<std::size_t>(1, ts.samples / 250);
    for (std::size_t k = 0; k < ts.samples && !quit_; ++k) {
      sampleAt(ts, k, sample);
      dashboard.addSample(sample);
      history_.push_back(sample);
      if (k % stride != 0 && k + 1 != ts.samples) continue;
      // The recorded field snapshot nearest the sample (a run records them every
      // field_interval_ms, `run --fields-every`).
      for (std::size_t f = 0; f < films; ++f) {
        const std::vector<double>& snapshots = replay_.snapshotTimes.at(f);
        const double t = snapshots.empty() ? ts.time[k] : std::clamp(ts.time[k], snapshots.front(), snapshots.back());
        const std::size_t index = snapshotAtTime(replay_, replayFile_, int(f), t);
        if (index != fieldsIndex[f]) fields[f] = readFieldSnapshot(replayFile_, int(f), fieldsIndex[f] = index);
      }
      timeline_.offer(liveFrame(dashboard, replayFile_, fields));
    }
    const CheckpointRead c = readCheckpoint(replayFile_);
    if (c.found) timeline_.addCheckpoint(c.checkpoint);
    // The play head.
    double head = ts.time.front();
    auto last = Clock::now();
    std::unique_lock lock(mutex_);
    status_ = "replay of " + replayFile_ + " (" + replay_.meta.status + ")";
    while (!quit_ && !restartRequested_) {
      const double dt = secondsSince(last);
      last = Clock::now();
      if (!paused_) head = pace_ > 0 ? head + pace_ * dt : ts.time.back();
      if (stepsLeft_ > 0) head += stepsLeft_ / replay_.layout.sampleRate, stepsLeft_ = 0;
      head = std::min(head, ts.time.back());
      FramePointer f = timeline_.at(head);
      if (f != latest_) {
        latest_ = f;
        ++dataVersion_;
      }
      time_ = head;
      rotorSpeed_ = f ? f->rotorSpeed : 0;
      finished_ = head >= ts.time.back();
      changed_.wait_for(lock, std::chrono::milliseconds(20));
    }
  }

  // ---------------------------------------------------------------- restart from here
  void restart() {
    double shown = 0;
    {
      std::lock_guard lock(mutex_);
      shown = shownTime_;
    }
    std::optional<RunCheckpoint> from = timeline_.checkpointAt(shown);
    const std::string dir = nextRunDir();
    LiveParameters next;
    {
      std::lock_guard lock(mutex_);
      next = next_;
    }
    const bool newParameters = parametersJson(next) != parametersJson(running_);
    // Another grid changes the size of the film state (the lubricant fraction per cell): no
    // checkpoint of this run fits it, the branch starts from the static equilibrium.
    const bool newGrid = next.innerGrid != running_.innerGrid || next.outerGrid != running_.outerGrid;
    const bool gridFromStart = newGrid && from.has_value();
    if (newGrid) from.reset();
    std::string parameterNote;
    if (newParameters) {
      // The branch's config: this run's with the new values, beside the run folders.
      const std::string file = dir + ".config.toml";
      std::string text;
      try {
        text = withParameters(baseToml_, next, file);
        parseRotorConfig(text, file);  // checked when set; a last check before a run uses it
        std::ofstream out(file);
        out << text;
        if (!out.flush()) throw InputError(file + ": cannot write the branch's config");
      } catch (const InputError& e) {
        std::lock_guard lock(mutex_);
        restartRequested_ = false;
        message_ = std::string("restart refused: ") + e.what();
        ++stateVersion_;
        return;
      }
      configPath_ = file;
      restartRequestedOnce_ = true;
      std::lock_guard lock(mutex_);
      baseToml_ = text;
      const json now = parametersJson(next), before = parametersJson(running_);
      for (const auto& [key, value] : now.items())
        if (before.value(key, json()) != value) parameterNote += fmt::format(", {} = {}", key, value.dump());
      running_ = next;
    }
    {
      std::lock_guard lock(mutex_);
      stopReason_ = from ? fmt::format("branched into {} at t = {:.6f} s", dir, from->time)
                         : fmt::format("restarted from the start as {}", dir);
    }
    changed_.notify_all();
    if (job_.joinable()) job_.join();
    if (!o_.replay.empty() && configPath_.empty()) {
      // The replayed run's own configuration, as its run.h5 recorded it.
      configPath_ = (std::filesystem::path(o_.out) / "replayed_config.toml").string();
      std::ofstream(configPath_) << replay_.meta.configToml;
      restartRequestedOnce_ = true;
    }
    if (from) {
      timeline_.truncateAfter(from->time);
      std::erase_if(history_, [&](const RunSample& s) { return s.time > from->time + 1e-12; });
    } else {
      timeline_.clear();
      history_.clear();
    }
    dashboard_.reset();
    {
      std::lock_guard lock(mutex_);
      restartRequested_ = false;
      seek_.reset();
      latest_ = timeline_.at(from ? from->time : -1e300);
      message_ = from ? fmt::format("branched at t = {:.3f} ms with the {} model{}", from->time * 1e3, nextModel_,
                                    parameterNote)
                 : gridFromStart ? fmt::format("restarted from the start with the {} model{} (a new film grid fits no "
                                               "checkpoint)", nextModel_, parameterNote)
                                 : fmt::format("restarted from the start with the {} model{} (no checkpoint at or "
                                               "before {:.3f} ms)", nextModel_, parameterNote, shown * 1e3);
      ++dataVersion_;
    }
    startJob(std::move(from));
  }

  // ---------------------------------------------------------------- the render thread
  PanelView panelView(const DashboardData& d) {
    std::lock_guard lock(mutex_);
    PanelView v;
    v.time = time_;
    v.rotorSpeed = rotorSpeed_;
    const auto [first, last] = timeline_.range();
    v.firstTime = first;
    v.lastTime = last;
    v.shownTime = d.time;
    v.scrubbing = seek_.has_value();
    v.paused = paused_;
    v.replay = !o_.replay.empty();
    v.finished = finished_;
    v.recording = recording_;
    v.pace = pace_;
    v.figure = figure_;
    v.films = filmNames_;
    v.film = film_;
    v.running = running_;
    v.next = next_;
    v.readout = readout_;
    v.runDir = runDir_;
    v.status = status_;
    v.model = model_;
    v.nextModel = nextModel_;
    v.message = message_;
    return v;
  }

  // The current figure as `rotorsim render` draws it, at 300 dpi.
  void snapshot(Renderer& renderer, const LiveFrame& d, VideoFigure figure, int film, const SurfaceCamera& camera,
                const std::string& file, const std::string& runDir) {
    const bool haveFilm = film >= 0 && std::size_t(film) < d.films.size();
    const FilmSpec& spec = haveFilm ? d.filmSpecs[std::size_t(film)] : d.filmSpec;
    const FilmResult& result = haveFilm ? d.films[std::size_t(film)] : d.film;
    const OrbitData& orbit = haveFilm ? d.orbits[std::size_t(film)] : d.orbit;
    Figure fig;
    if (figure == VideoFigure::Field) {
      fig = renderFieldFigure(renderer, spec, result);
    } else if (figure == VideoFigure::Surface) {
      // renderSurfaceFigure's picture from the camera the page shows.
      const FigureSize size;
      Scene s;
      s.width = size.width();
      s.height = size.height();
      s.dpi = size.dpi;
      drawPressureSurface(s, renderer.fonts(size.dpi), {0, 0, float(s.width), float(s.height)}, spec, result,
                          spec.name + ": pressure (" + cavitationModelName(spec.model) + ")", camera);
      fig = {renderer.render(s), {size.dpi, {{"Figure", "surface"}, {"Film", spec.name}}}};
    } else if (figure == VideoFigure::Orbit) {
      fig = renderOrbitFigure(renderer, orbit, FigureSize{});
    } else if (figure == VideoFigure::Waterfall) {
      fig = renderRunUpWaterfall(renderer, d.waterfall, "Waterfall to t = " + fmt::format("{:.4f} s", d.time), FigureSize{});
    } else if (figure == VideoFigure::Spectrogram) {
      fig = renderRunUpSpectrogram(renderer, d.waterfall, "Spectrogram to t = " + fmt::format("{:.4f} s", d.time),
                                   FigureSize{});
    } else if (figure == VideoFigure::Eccentricity) {
      fig = renderLinePlotFigure(renderer, d.eccentricity, FigureSize{}, "eccentricity");
    } else if (figure == VideoFigure::RingSpeed) {
      fig = renderLinePlotFigure(renderer, d.ringSpeedRatio, FigureSize{}, "ring-speed");
    } else {
      // The dashboard's 1920 x 1080 layout at 144 dpi, drawn at 300 dpi.
      DashboardOptions options;
      options.width = 4000;
      options.height = 2250;
      options.dpi = 300;
      options.multisample = true;
      fig = renderDashboardFigure(renderer, d, options);
    }
    fig.metadata.text.push_back({"Source", fmt::format("rotorsim live, {} at t = {:.6f} s", runDir, d.time)});
    writePng(file, fig.image, fig.metadata);
  }

  void renderLoop() {
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<LivePanel> panel;
    try {
      renderer = std::make_unique<Renderer>(ContextBackend::Auto, 4);
      panel = std::make_unique<LivePanel>();
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      message_ = std::string("cannot render: ") + e.what();
      std::fprintf(stderr, "rotorsim live: %s\n", message_.c_str());
      renderFailed_ = true;
      quit_ = true;
      changed_.notify_all();
      return;
    }
    JpegEncoder jpeg;
    const CpuMeter ownCpu, allCpu("llvmpipe");  // the render thread's; and with the rasterisers
    const CpuSample cpuStart = allCpu.now();
    StillPolicy still;
    InputMapper input;
    SurfaceCameraControl cameraControl;
    bool panelWantsMouse = false;
    float panelRight = 316;  // until the first panel frame says
    Scene scene;  // the last frame's
    // What a scene was built from: the same key, the same picture under the panel.
    struct SceneKey {
      FramePointer data;  // held: a freed frame's address may come back
      VideoFigure figure = VideoFigure::Dashboard;
      int film = -1;
      double azimuth = 0, elevation = 0, zoom = 0;
      int width = 0, height = 0;
      float left = 0;
      bool operator==(const SceneKey&) const = default;
    } drawnScene;
    std::unique_ptr<VideoEncoder> recorder;
    Image image, shown;
    long frameNumber = 0, drawnData = -1, drawnState = -1;
    FramePointer shownData;
    auto lastFrame = Clock::now();
    auto send = [&](JpegQuality q, bool isStill) {
      json h;
      h["frame"] = ++frameNumber;
      h["time_s"] = shownData ? shownData->time : 0.0;
      h["still"] = isStill;
      h["width"] = shown.width;
      h["height"] = shown.height;
      auto f = std::make_shared<EncodedFrame>();
      f->number = frameNumber;
      const auto t0 = Clock::now();
      const double cpu0 = ownCpu.now().thread;
      f->bytes = frameMessage(h, jpeg.encode(shown, q));
      costs_.add(costs_.jpeg, secondsSince(t0));
      costs_.add(costs_.cpu.jpeg, ownCpu.now().thread - cpu0);
      server_->broadcast(std::move(f));
    };
    bool drawAgain = false;  // a widget acted: its effect is drawn at once, not a period later
    while (!renderStop_) {
      {
        const CpuSample c = allCpu.now();
        costs_.cpu.renderThread.store(c.thread - cpuStart.thread);
        costs_.cpu.rasterisers.store(c.helpers - cpuStart.helpers);
      }
      const auto tick = Clock::now();
      bool inputWaiting = false, recentInput = false;
      {
        std::lock_guard lock(inputMutex_);
        for (InputEvent& e : events_) input.push(std::move(e));
        events_.clear();
        inputWaiting = input.pending();
        recentInput = secondsSince(lastInput_) < 0.5;
        std::lock_guard state(mutex_);
        if (!recording_ && (requestedWidth_ != width_ || requestedHeight_ != height_) && requestedWidth_ > 0) {
          width_ = requestedWidth_;
          height_ = requestedHeight_;
        }
      }
      FramePointer data;
      VideoFigure figure;
      int width, height, snapshots, film;
      std::string runDir;
      bool wantRecord, dirty, computing;
      {
        std::lock_guard lock(mutex_);
        data = seek_ ? timeline_.at(*seek_) : latest_;
        figure = figure_;
        film = film_;
        width = width_;
        height = height_;
        snapshots = pendingSnapshots_;
        wantRecord = recordWanted_;
        runDir = runDir_;
        // A recording gets every frame period, changed or not: the MP4 keeps wall time.
        dirty = recording_ || dataVersion_ != drawnData || stateVersion_ != drawnState || inputWaiting || recentInput ||
                panelActive_ || shown.width != width || shown.height != height;
        computing = !paused_ && !finished_ && !seek_ && !recording_ && !recentInput && !inputWaiting;
        drawnData = dataVersion_;
        drawnState = stateVersion_;
        if (data) shownTime_ = data->time;
      }
      try {
        // Recording and snapshots, asked for through the API or the panel.
        if (wantRecord && !recorder && data) {
          const std::string file =
              (std::filesystem::path(o_.out) / fmt::format("video-{}.mp4", videos_.size() + 1)).string();
          VideoEncoderOptions vo;
          vo.threads = 1;
          recorder = std::make_unique<VideoEncoder>(file, vo);
          recorder->begin(width, height, 30);
          std::lock_guard lock(mutex_);
          recording_ = true;
          videos_.push_back(file);
        } else if (!wantRecord && recorder) {
          recorder->finish();
          recorder.reset();
          std::lock_guard lock(mutex_);
          recording_ = false;
          message_ = "wrote " + videos_.back();
        }
        for (int k = 0; k < snapshots && data; ++k) {
          const std::string file =
              (std::filesystem::path(o_.out) / fmt::format("snapshot-{}.png", snapshots_.size() + 1)).string();
          SurfaceCamera camera;
          {
            std::lock_guard lock(mutex_);
            camera = camera_;
          }
          snapshot(*renderer, *data, figure, film, camera, file, runDir);
          std::lock_guard lock(mutex_);
          snapshots_.push_back(file);
          --pendingSnapshots_;
          message_ = "wrote " + file;
          ++stateVersion_;
        }
        const bool watched = server_->viewers() > 0 || recorder;
        if (!data || !watched || !dirty) {
          if (data && still.idle(secondsSince(startWall_)) == StillPolicy::Send::Sharp && shown.width > 0)
            send(kSharpJpeg, true);
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
          continue;
        }
        const InputFrame in = input.next();
        // The surface's camera follows drags and the wheel on it (not on the panel: ImGui's
        // wish for the pointer as of the last frame, the one the user sees).
        SurfaceCamera cameraNow;
        {
          std::lock_guard lock(mutex_);
          cameraNow = camera_;
        }
        if (figure == VideoFigure::Surface && !scene.surfaces.empty() &&
            cameraControl.update(in, panelWantsMouse, scene.surfaces.front().viewport, cameraNow)) {
          std::lock_guard lock(mutex_);
          camera_ = cameraNow;
          ++stateVersion_;
        } else if (figure != VideoFigure::Surface) {
          cameraControl.update(in, true, {}, cameraNow);  // keeps the button state; moves nothing
        }
        VideoFrameSpec spec;
        spec.width = width;
        spec.height = height;
        spec.figure = figure;
        spec.startSpeed = startHz_;
        spec.endSpeed = endHz_;
        spec.camera = cameraNow;
        spec.figureLeft = figure == VideoFigure::Dashboard ? 0.0f : panelRight + 8;
        if (film >= 0 && std::size_t(film) < data->films.size()) {
          spec.filmSpec = &data->filmSpecs[std::size_t(film)];
          spec.film = &data->films[std::size_t(film)];
          spec.orbit = &data->orbits[std::size_t(film)];
        }
        const auto sceneStart = Clock::now();
        const double sceneCpu0 = ownCpu.now().thread;
        // The same figure of the same instant as last time (a paused run, the pointer on the
        // panel or hovering): the scene and its pixels are reused and only the panel drawn.
        const SceneKey key{data, figure, film, cameraNow.azimuthDeg, cameraNow.elevationDeg, cameraNow.zoom,
                           width, height, spec.figureLeft};
        const bool sameScene = key == drawnScene;
        if (!sameScene) {
          scene = buildVideoFrameScene(renderer->fonts(videoFrameDpi(height)), *data, spec);
          drawnScene = key;
          costs_.add(costs_.scene, secondsSince(sceneStart));
          costs_.add(costs_.cpu.layout, ownCpu.now().thread - sceneCpu0);
        } else {
          costs_.reused.fetch_add(1);
        }
        // The read-out under the pointer, from the picture about to be shown.
        const std::string readout = readoutAt(scene, in.mouseX, in.mouseY);
        {
          std::lock_guard lock(mutex_);
          readout_ = readout;
        }
        const auto panelStart = Clock::now();
        const double panelCpu0 = ownCpu.now().thread;
        const PanelResult pr = panel->frame(in, width, height, secondsSince(lastFrame), panelView(*data));
        costs_.add(costs_.panel, secondsSince(panelStart));
        costs_.add(costs_.cpu.panelBuild, ownCpu.now().thread - panelCpu0);
        lastFrame = Clock::now();
        panelWantsMouse = pr.wantMouse;
        panelRight = pr.right;
        drawAgain = !pr.commands.empty();
        for (const LiveCommand& c : pr.commands) {
          std::string error;
          apply(c, error);
          if (!error.empty()) {
            std::lock_guard lock(mutex_);
            message_ = error;
          }
        }
        renderer->render(scene, panel->overlay(), image, sameScene);
        const RenderTimes& rt = renderer->lastTimes();
        costs_.add(costs_.draw, rt.draw());
        costs_.add(costs_.readback, rt.readback.wall);
        costs_.regionsDrawn.fetch_add(rt.regionsDrawn);
        costs_.regionsReused.fetch_add(rt.regionsReused);
        costs_.add(costs_.overlayRedrawnPx, rt.overlayRedrawnPx);
        costs_.add(costs_.cpu.sceneDraw, rt.scene.thread);
        costs_.add(costs_.cpu.sceneRasterisers, rt.scene.rasterisers);
        costs_.add(costs_.cpu.panelDraw, rt.overlay.thread);
        costs_.add(costs_.cpu.panelRasterisers, rt.overlay.rasterisers);
        costs_.add(costs_.cpu.readback, rt.readback.thread);
        costs_.add(costs_.cpu.readbackRasterisers, rt.readback.rasterisers);
        costs_.frames.fetch_add(1);
        const bool changedPicture = image.width != shown.width || image.height != shown.height || image.rgba != shown.rgba;
        std::swap(image, shown);
        shownData = data;
        {
          std::lock_guard lock(mutex_);
          widgets_ = pr.widgets;
          panelActive_ = pr.active;
          ++framesRendered_;
        }
        if (still.rendered(changedPicture, secondsSince(startWall_)) == StillPolicy::Send::Fast) send(kFastJpeg, false);
        if (recorder) recorder->writeFrame(shown);
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        message_ = std::string("render: ") + e.what();
        recordWanted_ = false;
        pendingSnapshots_ = 0;
        recorder.reset();
        recording_ = false;
      }
      // Until the next frame period, unless input arrives: it is drawn at once.
      const auto next = tick + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(computing ? kRunningFramePeriod : kFramePeriod));
      while (!drawAgain && !input.pending() && Clock::now() < next) {
        {
          std::lock_guard lock(inputMutex_);
          if (!events_.empty()) break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    }
    if (recorder) {
      try {
        recorder->finish();
      } catch (const std::exception&) {
      }
    }
  }

  LiveOptions o_;
  RotorConfig config_;
  std::string token_;
  std::unique_ptr<LiveServer> server_;

  // Everything below mutex_ is shared between the threads.
  std::mutex mutex_;
  std::condition_variable changed_;
  std::atomic<bool> quit_{false};
  bool paused_ = false, ctrlC_ = false, finished_ = false, restartRequested_ = false;
  int stepsLeft_ = 0;
  double pace_ = 0;
  bool paceAnchored_ = false;
  Clock::time_point paceWall_;
  double paceSim_ = 0;
  VideoFigure figure_ = VideoFigure::Dashboard;
  std::vector<std::string> filmNames_;
  int film_ = 0;  // the film the field and surface figures show (and whose bearing's orbits)
  SurfaceCamera camera_;
  std::string readout_;
  // The run parameters of the running run and those a restart will take; the config text
  // they are written into (the running run's).
  LiveParameters running_, next_;
  std::string baseToml_;
  std::optional<double> seek_;
  double shownTime_ = 0, time_ = 0, rotorSpeed_ = 0;
  std::string model_, nextModel_, runDir_, status_ = "starting", message_, stopReason_;
  std::vector<std::string> runs_, snapshots_, videos_;
  int pendingSnapshots_ = 0;
  bool recordWanted_ = false, recording_ = false, panelActive_ = false, renderFailed_ = false;
  FramePointer latest_;
  long dataVersion_ = 0, stateVersion_ = 0, framesRendered_ = 0;
  int width_, height_;
  std::map<std::string, WidgetRect> widgets_;
  Clock::time_point lastPublish_{}, startWall_ = Clock::now();

  std::mutex inputMutex_;  // the network thread's input for the render thread
  std::vector<InputEvent> events_;
  int requestedWidth_ = 0, requestedHeight_ = 0;
  Clock::time_point lastInput_{};

  LiveTimeline timeline_;
  // Sums of the render thread's work per rendered frame [s], read by the API.
  struct FrameCosts {
    std::atomic<double> scene{0}, panel{0}, draw{0}, readback{0}, jpeg{0}, overlayRedrawnPx{0};
    std::atomic<long> frames{0}, reused{0}, regionsDrawn{0}, regionsReused{0};
    // The simulation thread's [s]: publishing frames, and the per-sample bookkeeping.
    std::atomic<double> publish{0}, samples{0};
    std::atomic<long> publishes{0};
    // CPU time [s]: per part of a frame (sums), and all of the render thread and rasterisers.
    struct {
      std::atomic<double> layout{0}, panelBuild{0}, sceneDraw{0}, sceneRasterisers{0}, panelDraw{0},
          panelRasterisers{0}, readback{0}, readbackRasterisers{0}, jpeg{0}, renderThread{0}, rasterisers{0};
    } cpu;
    static void add(std::atomic<double>& sum, double v) { sum.store(sum.load() + v); }  // one writer
  } costs_;
  std::atomic<bool> renderStop_{false};

  // The simulation thread's own.
  std::thread job_;
  std::unique_ptr<DashboardBuilder> dashboard_;
  std::vector<RunSample> history_;
  std::vector<FieldSnapshot> fields_;  // per film
  long checkpointEvery_ = 1;
  double startHz_ = 0, endHz_ = 0;
  std::string configPath_;
  bool restartRequestedOnce_ = false;
  std::string replayFile_;
  RunData replay_;
};

}  // namespace

int runLiveSession(const LiveOptions& options) {
  Session session(options);
  return session.run();
}

}  // namespace rotorsim::app
