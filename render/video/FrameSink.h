#pragma once
// Where the frames of a video go: an H.264 MP4 file (VideoEncoder.h) or a folder of PNG
// files (PngSequence.h). The video pipeline calls begin() once, writeFrame() once per frame
// in order, and finish() once; frame k is shown at k / fps seconds (constant frame rate).
#include <string>

#include "render/Image.h"

namespace rotorsim {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Sizes in pixels, fps in frames per second. Throws InputError for a size or rate the
  // sink cannot take or an output it cannot create.
  virtual void begin(int width, int height, int fps) = 0;
  // An image of the size given to begin(), rows top-down (render/Image.h).
  virtual void writeFrame(const Image& frame) = 0;
  // Completes the output (flushes the encoder, writes the file's index). Idempotent.
  virtual void finish() = 0;
  virtual long framesWritten() const = 0;
  // What is written where, for messages ("runup.mp4", "frames/frame_%05d.png").
  virtual std::string target() const = 0;
};

}  // namespace rotorsim
