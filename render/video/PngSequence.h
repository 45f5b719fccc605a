#pragma once
// Frames as numbered PNG files in a folder (frame_00000.png, frame_00001.png, ...): lossless,
// for editing or for an encoder of one's own, e.g.
//   ffmpeg -framerate 30 -i DIR/frame_%05d.png -c:v libx264 -pix_fmt yuv420p out.mp4
#include <string>

#include "render/Png.h"
#include "render/video/FrameSink.h"

namespace rotorsim {

class PngSequence final : public FrameSink {
 public:
  // The folder is created if missing (parents too).
  explicit PngSequence(std::string folder, double dpi = 144);
  // Even sizes only, like the video (the frames are meant to be encoded as yuv420p);
  // InputError if the folder cannot be created or is not writable.
  void begin(int width, int height, int fps) override;
  void writeFrame(const Image& frame) override;
  void finish() override {}
  long framesWritten() const override { return frames_; }
  std::string target() const override { return folder_ + "/frame_%05d.png"; }
  // The file of frame k.
  std::string framePath(long k) const;

 private:
  std::string folder_;
  PngMetadata meta_;
  int width_ = 0, height_ = 0;
  long frames_ = 0;
};

}  // namespace rotorsim
