#include "render/video/VideoFrame.h"

#include <algorithm>
#include <cmath>

#include "render/DashboardFigure.h"
#include "render/FieldFigure.h"
#include "render/PlotFigures.h"
#include "render/SceneRegion.h"
#include "render/ThreeDFigures.h"
#include "render/video/FrameOverlay.h"

namespace rotorsim {

namespace {

const std::vector<VideoFigure> kFigures = {VideoFigure::Dashboard,   VideoFigure::Field,       VideoFigure::Surface,
                                           VideoFigure::Orbit,       VideoFigure::Waterfall,   VideoFigure::Spectrogram,
                                           VideoFigure::Eccentricity, VideoFigure::RingSpeed};

// The models whose colours the frame shows: the run's, and the first orbit trace's (the
// orbit plot colours only its first trace by model; the others get series colours).
std::vector<std::string> modelsShown(const DashboardData& d) {
  std::vector<std::string> models;
  if (!d.model.empty()) models.push_back(d.model);
  if (!d.orbit.traces.empty()) {
    const std::string& m = d.orbit.traces.front().model;
    if (!m.empty() && m != d.model) models.push_back(m);
  }
  return models;
}

}  // namespace

const char* videoFigureName(VideoFigure f) {
  switch (f) {
    case VideoFigure::Dashboard: return "dashboard";
    case VideoFigure::Field: return "field";
    case VideoFigure::Surface: return "surface";
    case VideoFigure::Orbit: return "orbit";
    case VideoFigure::Waterfall: return "waterfall";
    case VideoFigure::Spectrogram: return "spectrogram";
    case VideoFigure::Eccentricity: return "eccentricity";
    case VideoFigure::RingSpeed: return "ring-speed";
  }
  return "?";
}

bool parseVideoFigure(const std::string& name, VideoFigure& out) {
  for (VideoFigure f : kFigures)
    if (name == videoFigureName(f)) {
      out = f;
      return true;
    }
  return false;
}

std::string videoFigureNames() {
  std::string s;
  for (VideoFigure f : kFigures) s += (s.empty() ? "" : ", ") + std::string(videoFigureName(f));
  return s;
}

const std::vector<VideoFigure>& videoFigures() { return kFigures; }

double videoFrameDpi(int height) { return 144.0 * height / 1080.0; }

Scene buildVideoFrameScene(const FontSet& fonts, const DashboardData& d, const VideoFrameSpec& spec) {
  const float W = float(spec.width), H = float(spec.height);
  const float strip = frameOverlayHeight(fonts), figureH = H - strip;
  Scene s;
  if (spec.figure == VideoFigure::Dashboard) {
    DashboardOptions o;
    o.width = spec.width;
    o.height = int(figureH);
    o.dpi = fonts.dpi();
    o.multisample = false;
    // The dashboard is laid out in the upper part; its pixel coordinates (y down from the
    // top) stay valid in the taller frame.
    s = buildDashboardScene(fonts, d, o);
  } else {
    s.dpi = fonts.dpi();
    s.samples = 1;
    s.canvas.feather = s.underlay.feather = 1.0f;
    s.width = spec.width;
    s.height = int(figureH);
    const FilmSpec& filmSpec = spec.filmSpec ? *spec.filmSpec : d.filmSpec;
    const FilmResult& film = spec.film ? *spec.film : d.film;
    const PixelRect all{std::clamp(spec.figureLeft, 0.0f, W / 2), 0, W, figureH};
    switch (spec.figure) {
      case VideoFigure::Field: {
        FieldFigureOptions fo;
        fo.contourCount = 4;
        drawFieldPanels(s, fonts, all, filmSpec, film, fo);
        break;
      }
      case VideoFigure::Surface:
        drawPressureSurface(s, fonts, all, filmSpec, film,
                            filmSpec.name + ": pressure (" + cavitationModelName(filmSpec.model) + ")", spec.camera);
        break;
      case VideoFigure::Orbit: drawOrbitPlot(s, fonts, all, spec.orbit ? *spec.orbit : d.orbit); break;
      case VideoFigure::Waterfall:  // a region, as on the dashboard: it changes only when a slice arrives
        drawAsRegion(s, all, [&](Scene& part) { drawWaterfall(part, fonts, all, d.waterfall, "Waterfall so far"); });
        break;
      case VideoFigure::Spectrogram: drawSpectrogram(s, fonts, all, d.waterfall, "Spectrogram so far"); break;
      case VideoFigure::Eccentricity: drawLinePlot(s, fonts, all, d.eccentricity); break;
      default: drawLinePlot(s, fonts, all, d.ringSpeedRatio); break;
    }
  }
  s.width = spec.width;
  s.height = spec.height;

  FrameOverlayData o;
  o.time = d.time;
  o.rotorSpeed = d.rotorSpeed;
  o.startSpeed = spec.startSpeed;
  o.endSpeed = spec.endSpeed;
  o.ringNames = d.ringNames;
  o.ringSpeeds = d.ringSpeeds;
  o.minFraction = d.minFraction;
  o.models = modelsShown(d);
  o.timeAndSpeedOnly = spec.figure == VideoFigure::Dashboard;
  drawFrameOverlay(s, fonts, {0, figureH, W, H}, o);
  return s;
}

void renderVideoFrame(Renderer& renderer, const DashboardData& data, const VideoFrameSpec& spec, Image& out) {
  renderer.render(buildVideoFrameScene(renderer.fonts(videoFrameDpi(spec.height)), data, spec), out);
}

}  // namespace rotorsim
