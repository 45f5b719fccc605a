#include "app/RunUpVideo.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/InputError.h"
#include "render/RunFigureData.h"

namespace rotorsim::app {

RunUpVideo::RunUpVideo(const VideoOptions& options, const RunUpSimulation& sim, double t0, double duration,
                       const std::string& model, int renderDelayMs)
    : settings_(checkVideoOptions(options)), model_(model) {
  frames_ = placeFrames(settings_.placement, t0, duration);
  const RunUpProfile& p = sim.system().profile();
  startHz_ = p.speed(t0) / (2 * std::numbers::pi);
  endHz_ = p.speed(t0 + duration) / (2 * std::numbers::pi);
  record_.layout = sim.layout();
  record_.meta.model = model;
  VideoPipelineOptions po = videoPipelineOptions(settings_);
  po.artificialDelay = std::chrono::milliseconds(renderDelayMs);
  pipeline_ = std::make_unique<VideoPipeline>(makeFrameSink(options, settings_), po);
}

RunUpVideo::~RunUpVideo() = default;

std::string RunUpVideo::target() const { return pipeline_->sink().target(); }
long RunUpVideo::framesDone() const { return pipeline_->progress().encoded; }
std::string RunUpVideo::progress() const { return formatVideoProgress(pipeline_->progress(), frames_.count); }

void RunUpVideo::finish() { pipeline_->finish(); }
void RunUpVideo::abort(const std::string& reason) { pipeline_->abort(reason); }

void RunUpVideo::onSample(const RunUpSimulation& sim, const RunSample& s) {
  appendSample(record_.series, s);  // the in-memory record, laid out as run.h5's
  // Frames whose instant this sample reaches (the first sample at or after it).
  while (next_ < frames_.count && s.time >= frames_.at(next_) - 1e-12) {
    FrameSnapshot f;
    f.data = snapshot(sim, s);
    f.startSpeed = startHz_;
    f.endSpeed = endHz_;
    f.figure = settings_.figure;
    if (!pipeline_->push(std::move(f))) break;  // aborted
    ++next_;
  }
}

DashboardData RunUpVideo::snapshot(const RunUpSimulation& sim, const RunSample& s) {
  DashboardData d;
  const int film = 0;  // the first bearing's inner film: where the two-phase model matters most
  d.filmSpec = sim.system().bearing(0).innerSpec();
  d.film = sim.filmFields(film);
  const std::string& bearing = record_.layout.filmGeometry[film].bearing;
  d.orbit = orbitFromRun(record_, "run", bearing, s.time, 5.0);
  d.orbit.title = bearing + " orbits / clearance";
  // The waterfall so far, on the whole run's axes: speed from start to end, frequency up to
  // 1.25 x the top speed, amplitude up to the largest seen so far.
  const std::string dof = dashboardWaterfallDof(record_);
  try {
    const Waterfall w = waterfallFromRun(record_, "run", dof);
    d.waterfall = spectrumMapOf(w, dof);
    amplitudeMax_ = std::max(amplitudeMax_, *std::max_element(w.amplitude.begin(), w.amplitude.end()));
  } catch (const InputError&) {
    // Not yet one analysis window: an empty slice at the start speed.
    d.waterfall.speed = {startHz_};
    d.waterfall.frequency = {0.0, 1.25 * std::max(startHz_, endHz_)};
    d.waterfall.amplitude = {0.0, 0.0};
    d.waterfall.amplitudeLabel = "Amplitude of " + dof + " [\u00b5m]";
  }
  d.waterfall.speedMin = std::min(startHz_, endHz_);
  d.waterfall.speedMax = std::max(startHz_, endHz_);
  d.waterfall.frequencyMax = 1.25 * std::max(startHz_, endHz_);
  d.waterfall.amplitudeMax = amplitudeMax_ > 0 ? amplitudeMax_ : 1.0;
  d.time = s.time;
  d.rotorSpeed = s.rotorSpeed;
  d.ringNames = record_.layout.ringNames;
  d.ringSpeeds = s.ringSpeed;
  d.minFraction = *std::min_element(s.minFraction.begin(), s.minFraction.end());
  d.minGap = *std::min_element(s.minGap.begin(), s.minGap.end());
  d.model = model_;
  return d;
}

}  // namespace rotorsim::app
