// `rotorsim render --figure NAME --out FILE.png`: draws one figure off-screen (OSMesa, no
// display). With --input RUN.h5 the figure comes from a recorded run; without it, from the
// closed-form synthetic data of render/SyntheticData.h (Ocvirk film, whirl orbits, a run-up
// spectrum), which is what the golden-image tests draw.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "app/Commands.h"
#include "core/InputError.h"
#include "core/io/RunFile.h"
#include "render/DashboardFigure.h"
#include "render/FieldFigure.h"
#include "render/PlotFigures.h"
#include "render/RunFigureData.h"
#include "render/SyntheticData.h"
#include "render/ThreeDFigures.h"

namespace rotorsim::app {

namespace {

struct RenderOptions {
  std::string figure, out, input, size, film, dof;
  double widthMm = NAN, heightMm = NAN, dpi = NAN, time = NAN, filmLength = NAN;
  bool logAmplitude = false, gauge = false;
};

std::string allowedFigures() {
  std::string s;
  for (const std::string& n : figureNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// Print size from --size WxH [px] or --width-mm/--height-mm at --dpi (FIGURES.md defaults:
// 175 mm double column; the dashboard is a 1920 x 1080 video frame at 144 dpi).
FigureSize figureSize(const RenderOptions& o, bool video) {
  FigureSize s;
  s.dpi = std::isnan(o.dpi) ? (video ? 144 : 300) : o.dpi;
  if (!(s.dpi >= 36 && s.dpi <= 1200)) throw InputError("render: --dpi = " + number(s.dpi) + ": must be in [36, 1200]");
  if (video) s.widthPx = 1920, s.heightPx = 1080;
  if (!o.size.empty()) {
    int w = 0, h = 0;
    char extra = 0;
    if (std::sscanf(o.size.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 16 || h < 16 || w > 16384 || h > 16384)
      throw InputError("render: --size = " + o.size + ": must be WxH with 16 <= W, H <= 16384 [px]");
    s.widthPx = w;
    s.heightPx = h;
  } else if (!video) {
    if (!std::isnan(o.widthMm)) s.widthMm = o.widthMm;
    if (!std::isnan(o.heightMm)) s.heightMm = o.heightMm;
    if (!(s.widthMm >= 10 && s.widthMm <= 2000))
      throw InputError("render: --width-mm = " + number(s.widthMm) + ": must be in [10, 2000] [mm]");
    if (!(s.heightMm >= 10 && s.heightMm <= 2000))
      throw InputError("render: --height-mm = " + number(s.heightMm) + ": must be in [10, 2000] [mm]");
    if (s.width() > 16384 || s.height() > 16384)
      throw InputError("render: " + number(s.widthMm) + " x " + number(s.heightMm) + " mm at " + number(s.dpi) +
                       " dpi: more than 16384 px a side");
  }
  // A video frame is encoded as yuv420: both sides must be even.
  if (video && (s.width() % 2 || s.height() % 2))
    throw InputError("render: --size = " + std::to_string(s.width()) + "x" + std::to_string(s.height()) +
                     ": video frame sides must be even [px]");
  return s;
}

// The pieces of a recorded run the figures need.
struct RunInput {
  std::string path;
  RunData run;
};

FilmExample fieldFromRun(const RunInput& in, const RenderOptions& o) {
  const int film = filmIndexInRun(in.run, in.path, o.film);
  const auto& times = in.run.snapshotTimes.at(film);
  if (times.empty()) throw InputError(in.path + ": film " + in.run.layout.filmNames[film] + " has no field snapshots");
  // The run file does not store film geometry: the axial length comes from --film-length.
  if (!(o.filmLength > 0 && o.filmLength < 1e4))
    throw InputError("render: --film-length = " + number(o.filmLength) +
                     ": the field from a run file needs the film's axial length, in (0, 1e4) [mm]");
  std::size_t index = times.size() - 1;  // newest, unless --time picks the nearest
  if (!std::isnan(o.time)) {
    // A time outside the recorded snapshots is an error, not silently the nearest end.
    const double slack = times.size() > 1 ? 0.5 * (times.back() - times.front()) / (times.size() - 1) : 0.0;
    if (!(o.time >= times.front() - slack && o.time <= times.back() + slack))
      throw InputError("render: --time = " + number(o.time) + ": outside the run's field snapshots, must be in [" +
                       number(times.front()) + ", " + number(times.back()) + "] [s]");
    index = 0;
    for (std::size_t k = 1; k < times.size(); ++k)
      if (std::abs(times[k] - o.time) < std::abs(times[index] - o.time)) index = k;
  }
  return filmFromSnapshot(in.run, in.path, film, readFieldSnapshot(in.path, film, index), o.filmLength * 1e-3);
}

int runRender(const RenderOptions& o) {
  const auto& names = figureNames();
  if (std::find(names.begin(), names.end(), o.figure) == names.end())
    throw InputError("render: --figure = " + o.figure + ": must be one of " + allowedFigures());
  if (o.out.empty()) throw InputError("render: --out is required (a .png file)");
  const bool video = o.figure == "dashboard";
  const FigureSize size = figureSize(o, video);

  std::unique_ptr<RunInput> in;
  if (!o.input.empty()) {
    in = std::make_unique<RunInput>();
    in->path = o.input;
    in->run = readRunFile(o.input);  // InputError for missing / non-HDF5 / wrong layout
  }
  auto notFromRun = [&](const std::string& why) {
    throw InputError("render: --figure = " + o.figure + " with --input: " + why +
                     " (without --input it draws synthetic data)");
  };

  Renderer renderer;
  Figure fig;
  if (o.figure == "field" || o.figure == "surface") {
    const FilmExample film = in ? fieldFromRun(*in, o) : ocvirkFilm();
    if (o.figure == "field") {
      FieldFigureOptions fo;
      fo.size = size;
      fo.gaugePressure = o.gauge;
      fig = renderFieldFigure(renderer, film.spec, film.result, fo);
    } else {
      fig = renderSurfaceFigure(renderer, film.spec, film.result, size);
    }
  } else if (o.figure == "orbit") {
    if (in) notFromRun("orbits need the bearing layout (journal/ring dof pairs and clearances), not in run.h5 yet");
    fig = renderOrbitFigure(renderer, whirlOrbits(), size);
  } else if (o.figure == "spectrogram" || o.figure == "waterfall") {
    SpectrumMap m = in ? spectrumFromRun(in->run, in->path, o.dof) : runUpSpectrum();
    m.logAmplitude = o.logAmplitude;
    fig = o.figure == "spectrogram" ? renderSpectrogramFigure(renderer, m, size)
                                    : renderWaterfallFigure(renderer, m, size);
  } else if (o.figure == "eccentricity") {
    if (in) notFromRun("eccentricities need the bearing clearances, not in run.h5 yet");
    fig = renderLinePlotFigure(renderer, eccentricityCurves(), size, "eccentricity");
  } else if (o.figure == "ring-speed") {
    fig = renderLinePlotFigure(renderer, in ? ringSpeedFromRun(in->run, in->path) : ringSpeedCurves(), size, "ring-speed");
  } else {  // dashboard
    if (in) notFromRun("the dashboard needs orbits and film geometry, not in run.h5 yet");
    DashboardOptions d;
    d.width = size.width();
    d.height = size.height();
    d.dpi = size.dpi;
    fig = renderDashboardFigure(renderer, dashboardExample(0.7), d);
  }
  fig.metadata.text.push_back({"Source", in ? o.input : std::string("synthetic closed-form data")});
  writePng(o.out, fig.image, fig.metadata);
  std::printf("wrote %s: %s, %dx%d px at %g dpi, from %s\n", o.out.c_str(), o.figure.c_str(), fig.image.width,
              fig.image.height, size.dpi, in ? o.input.c_str() : "synthetic data (no --input)");
  return 0;
}

}  // namespace

void registerRenderCommand(CLI::App& app, CommandAction& run) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* c = app.add_subcommand("render", "Draw one figure to a PNG file, off-screen (no display needed)");
  c->add_option("--figure", o->figure, "Figure: " + allowedFigures())->required();
  c->add_option("--out", o->out, "Output PNG file")->required();
  c->add_option("--input", o->input,
                "Recorded run (DIR/run.h5); without it the figure is drawn from synthetic closed-form data");
  c->add_option("--size", o->size, "Size in pixels WxH (overrides --width-mm/--height-mm) [px]");
  c->add_option("--width-mm", o->widthMm, "Print width [mm] (default 175, double column; 85 single)");
  c->add_option("--height-mm", o->heightMm, "Print height [mm] (default 110)");
  c->add_option("--dpi", o->dpi, "Resolution [dots per inch] (default 300; dashboard 144)");
  c->add_option("--film", o->film, "Film to draw for field/surface from a run (default: the first)");
  c->add_option("--time", o->time, "Snapshot time for field/surface from a run (nearest; default last) [s]");
  c->add_option("--film-length", o->filmLength, "Axial film length for field/surface from a run [mm]");
  c->add_option("--dof", o->dof, "Degree of freedom whose spectrum spectrogram/waterfall show (default: first)");
  c->add_flag("--log-amplitude", o->logAmplitude, "Spectrogram/waterfall: log10 of the amplitude");
  c->add_flag("--gauge", o->gauge, "Field: gauge pressure p - p_amb on a diverging colour map");
  c->callback([o, &run] { run = [o] { return runRender(*o); }; });
}

}  // namespace rotorsim::app
