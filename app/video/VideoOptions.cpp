#include "app/video/VideoOptions.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/InputError.h"
#include "render/video/PngSequence.h"

namespace rotorsim {

namespace {

std::string number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// The file's folder must exist and take files now, not after an hour of simulation:
// tried by creating the file (removed again if it was not there before).
void checkCreatable(const std::string& option, const std::string& path) {
  namespace fs = std::filesystem;
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(option + " " + path + ": is a folder, give a file name");
  if (!fs::is_directory(folder, ec)) throw InputError(option + " " + path + ": cannot create (no folder " + folder.string() + ")");
  const bool existed = fs::exists(path, ec);
  if (!std::ofstream(path, std::ios::app))
    throw InputError(option + " " + path + ": cannot create (folder " + folder.string() + " is not writable)");
  if (!existed) fs::remove(path, ec);
}

// A folder of frames: made now (with its parents) and tried with a file.
void checkFramesFolder(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(path, ec);
  const std::string probe = (fs::path(path) / ".rotorsim-write-test").string();
  if (ec || !fs::is_directory(path) || !std::ofstream(probe))
    throw InputError("--frames " + path + ": cannot create the folder or write into it" +
                     (ec ? " (" + ec.message() + ")" : std::string()));
  fs::remove(probe, ec);
}

}  // namespace

void addVideoOptions(CLI::App& c, VideoOptions& o, bool withSizeAndFigure) {
  CLI::Option* video = c.add_option("--video", o.video, "Write the run-up as an H.264 MP4 video (yuv420p, BT.709) to this file");
  CLI::Option* frames = c.add_option("--frames", o.frames, "Write the video frames as PNG files DIR/frame_00000.png ... instead");
  video->excludes(frames);
  c.add_option("--fps", o.fps, "Video frame rate [1/s] (default 30)");
  CLI::Option* seconds = c.add_option("--video-seconds", o.videoSeconds,
                                      "Length of the video for the whole run-up [s] (default 20)");
  CLI::Option* slowdown = c.add_option("--slowdown", o.slowdown,
                                       "Instead of --video-seconds: seconds of video per simulated second [-]");
  seconds->excludes(slowdown);
  if (withSizeAndFigure) {
    c.add_option("--size", o.size, "Video frame size WxH, both even [px] (default 1920x1080)");
    c.add_option("--figure", o.figure, "What the video shows: " + videoFigureNames() + " (default dashboard)");
  }
  c.add_option("--crf", o.crf, "x264 constant rate factor, 0 (lossless) .. 51 (default 18: about visually lossless)");
  c.add_option("--preset", o.preset, "x264 preset, ultrafast .. veryslow: encoding speed against file size (default veryfast)");
}

VideoSettings checkVideoOptions(const VideoOptions& o) {
  VideoSettings s;
  if (!o.video.empty() && !o.frames.empty()) throw InputError("--video and --frames: give one of them");
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 16 || h < 16 || w > 16384 || h > 16384)
    throw InputError("--size " + o.size + ": must be WxH with 16 <= W, H <= 16384 [px]");
  checkEvenVideoSize(w, h);
  s.width = w;
  s.height = h;
  if (o.fps < 1 || o.fps > 240) throw InputError("--fps = " + std::to_string(o.fps) + ": must be in [1, 240] [1/s]");
  s.placement.fps = o.fps;
  if (!std::isnan(o.slowdown)) {
    if (!(o.slowdown > 0 && o.slowdown <= 1e6))
      throw InputError("--slowdown = " + number(o.slowdown) + ": must be in (0, 1e6] [s of video per s simulated]");
    s.placement.slowdown = o.slowdown;
  } else if (!(o.videoSeconds > 0 && o.videoSeconds <= 86400)) {
    throw InputError("--video-seconds = " + number(o.videoSeconds) + ": must be in (0, 86400] [s]");
  }
  s.placement.videoSeconds = o.videoSeconds;
  if (!parseVideoFigure(o.figure, s.figure))
    throw InputError("--figure = " + o.figure + ": must be one of " + videoFigureNames());
  s.encoder.crf = o.crf;
  s.encoder.preset = o.preset;
  checkVideoEncoderOptions(s.encoder);
  if (!o.video.empty()) checkCreatable("--video", o.video);
  if (!o.frames.empty()) checkFramesFolder(o.frames);
  return s;
}

std::unique_ptr<FrameSink> makeFrameSink(const VideoOptions& o, const VideoSettings& s) {
  if (!o.video.empty()) return std::make_unique<VideoEncoder>(o.video, s.encoder);
  if (!o.frames.empty()) return std::make_unique<PngSequence>(o.frames, videoFrameDpi(s.height));
  throw std::logic_error("makeFrameSink: neither --video nor --frames");
}

VideoPipelineOptions videoPipelineOptions(const VideoSettings& s) {
  VideoPipelineOptions p;
  p.width = s.width;
  p.height = s.height;
  p.fps = s.placement.fps;
  return p;
}

}  // namespace rotorsim
