#include "render/video/PngSequence.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "core/InputError.h"
#include "render/video/VideoEncoder.h"

namespace rotorsim {

PngSequence::PngSequence(std::string folder, double dpi) : folder_(std::move(folder)) { meta_.dpi = dpi; }

void PngSequence::begin(int width, int height, int fps) {
  checkEvenVideoSize(width, height);
  if (fps < 1 || fps > 1000) throw InputError("--fps = " + std::to_string(fps) + ": must be in [1, 1000] [1/s]");
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec || !std::filesystem::is_directory(folder_))
    throw InputError("--frames " + folder_ + ": cannot create the folder (" + ec.message() + ")");
  // Probe that files can be made there now, not after the first frame has been rendered.
  const std::string probe = folder_ + "/.rotorsim-write-test";
  if (!std::ofstream(probe)) throw InputError("--frames " + folder_ + ": folder is not writable");
  std::filesystem::remove(probe, ec);
  width_ = width;
  height_ = height;
  meta_.text = {{"Frame rate", std::to_string(fps) + " 1/s"}};
}

std::string PngSequence::framePath(long k) const {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%05ld.png", k);
  return folder_ + name;
}

void PngSequence::writeFrame(const Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("PngSequence: frame of " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", the sequence is " + std::to_string(width_) + "x" +
                                std::to_string(height_));
  writePng(framePath(frames_), frame, meta_);
  ++frames_;
}

}  // namespace rotorsim
