#pragma once
// H.264 in an MP4 file through FFmpeg's libraries (libavcodec's libx264, libavformat's mp4
// muxer, libswscale): 8-bit yuv420p, limited range, tagged BT.709 (primaries, transfer,
// matrix), which is what players assume for HD video; the RGB -> YCbCr conversion uses the
// BT.709 coefficients so the tags tell the truth. The index (moov) is moved to the front
// (+faststart) so a browser can start playing before the whole file has arrived.
// Timestamps come from the frame index at a constant frame rate.
#include <memory>
#include <string>

#include "render/video/FrameSink.h"

namespace rotorsim {

struct VideoEncoderOptions {
  // x264's constant rate factor: 0 lossless .. 51 worst; 18 is about visually lossless
  // for 8-bit video, and thin plot lines and text suffer first at higher values.
  double crf = 18;
  // x264 preset: speed against size at the same quality (ultrafast ... veryslow).
  // veryfast: on 1080p dashboards (tests/bench/bench_video.cpp, one thread) it encodes a
  // frame in 14.6 ms of CPU against medium's 21.1 ms (render + encode: 35 against 52 ms a
  // frame) for a file 4 % larger and 48.1 instead of 49.3 dB PSNR; ultrafast (7.4 ms)
  // would make files 2.7 times the size.
  std::string preset = "veryfast";
  // x264 threads. 1: the encoder stays on the render thread, so the simulation keeps the
  // other core (`run --video` on 2 cores); 0 = x264's own choice (1.5 per core), for
  // `render --video` where nothing else runs.
  int threads = 1;
};

// x264's preset names, fastest first.
const char* const* x264PresetNames();
// InputError unless crf is in [0, 51] and the preset is one of x264PresetNames().
void checkVideoEncoderOptions(const VideoEncoderOptions& options);

class VideoEncoder final : public FrameSink {
 public:
  explicit VideoEncoder(std::string path, VideoEncoderOptions options = {});
  // An unfinished encoder finishes here (frames so far become a playable file); errors are
  // swallowed, since a destructor cannot report them.
  ~VideoEncoder() override;
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // InputError for an odd size ("--size 1919x1080: width and height must be even (yuv420p)"),
  // fps outside [1, 1000] or a file that cannot be created; std::runtime_error if FFmpeg
  // has no libx264 or refuses the settings.
  void begin(int width, int height, int fps) override;
  void writeFrame(const Image& frame) override;
  void finish() override;
  long framesWritten() const override { return frames_; }
  std::string target() const override { return path_; }

 private:
  struct Codec;  // the FFmpeg objects
  std::string path_;
  VideoEncoderOptions options_;
  std::unique_ptr<Codec> codec_;
  long frames_ = 0;
  bool finished_ = false;
};

// InputError unless both sides are even (yuv420p halves the chroma planes in both
// directions) and positive.
void checkEvenVideoSize(int width, int height);

}  // namespace rotorsim
