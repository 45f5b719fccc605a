#pragma once
// The command-line options of a video (`rotorsim run --video`, `rotorsim render --video`)
// and their checks: each bad value is a one-line InputError naming the option and what is
// allowed (main() prints it and exits 2), raised before anything is simulated.
#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "app/video/FramePlacement.h"
#include "app/video/VideoPipeline.h"
#include "render/video/FrameSink.h"
#include "render/video/VideoEncoder.h"
#include "render/video/VideoFrame.h"

namespace rotorsim {

struct VideoOptions {
  std::string video;   // --video OUT.mp4
  std::string frames;  // --frames DIR
  int fps = 30;
  double videoSeconds = 20;
  double slowdown = NAN;  // NAN: not given
  std::string size = "1920x1080";
  std::string figure = "dashboard";
  double crf = 18;
  std::string preset = "veryfast";
  bool wanted() const { return !video.empty() || !frames.empty(); }
};

// Adds --video, --frames, --fps, --video-seconds | --slowdown, --crf, --preset and, unless
// the command has its own (`render` has), --size and --figure.
void addVideoOptions(CLI::App& command, VideoOptions& options, bool withSizeAndFigure = true);

// The options checked and parsed.
struct VideoSettings {
  int width = 1920, height = 1080;
  VideoFigure figure = VideoFigure::Dashboard;
  FramePlacement placement;
  VideoEncoderOptions encoder;
};

// InputError for: an odd or malformed --size, --fps outside [1, 240], --video-seconds or
// --slowdown <= 0, an unknown --figure, a bad --crf/--preset, an output that cannot be
// created (the folder is missing or not writable), --video together with --frames.
VideoSettings checkVideoOptions(const VideoOptions& options);

// The MP4 encoder for --video, else the PNG sequence for --frames.
std::unique_ptr<FrameSink> makeFrameSink(const VideoOptions& options, const VideoSettings& settings);
VideoPipelineOptions videoPipelineOptions(const VideoSettings& settings);

}  // namespace rotorsim
