// The H.264 MP4 writer, read back by Debian's ffprobe/ffmpeg (FfmpegTools.h).
#include "render/video/VideoEncoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "core/InputError.h"
#include "render/ImageCompare.h"
#include "render/SyntheticData.h"
#include "render/video/VideoFrame.h"
#include "tests/video/FfmpegTools.h"
#include "tests/video/TempFiles.h"

namespace rotorsim {
namespace {

using test::decodeFrame;
using test::probeVideo;
using test::ScratchFolder;

constexpr int kWidth = 640, kHeight = 360, kFps = 30, kFrames = 30;

// The synthetic run-up (render/SyntheticData.h): frame k at fraction k / (frames - 1).
DashboardData syntheticFrame(int k, int frames) { return dashboardExample(double(k) / (frames - 1)); }

VideoFrameSpec smallSpec() {
  VideoFrameSpec s;
  s.width = kWidth;
  s.height = kHeight;
  const SpectrumMap full = runUpSpectrum(60, 200, 1000);
  s.startSpeed = full.speed.front();
  s.endSpeed = full.speed.back();
  return s;
}

// The top-level boxes of an ISO base media file (ISO/IEC 14496-12: 32-bit big-endian size,
// then a four-letter type; size 1 = a 64-bit size follows), in file order.
std::vector<std::string> topLevelBoxes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> boxes;
  std::size_t at = 0;
  while (at + 8 <= bytes.size()) {
    std::uint64_t size = (std::uint64_t(bytes[at]) << 24) | (bytes[at + 1] << 16) | (bytes[at + 2] << 8) | bytes[at + 3];
    boxes.emplace_back(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    if (size == 1 && at + 16 <= bytes.size()) {
      size = 0;
      for (int b = 0; b < 8; ++b) size = (size << 8) | bytes[at + 8 + b];
    }
    if (size < 8) break;
    at += size;
  }
  return boxes;
}

class VideoEncoderTest : public ::testing::Test {
 protected:
  // One 30-frame video of the synthetic run-up, encoded once for all tests (the stills are
  // kept for the comparisons).
  static void SetUpTestSuite() {
    scratch_ = new ScratchFolder("video-encoder");
    stills_ = new std::vector<Image>;
    Renderer renderer;
    VideoEncoder encoder(scratch_->file("runup.mp4"));  // defaults: CRF 18, veryfast, 1 thread
    encoder.begin(kWidth, kHeight, kFps);
    for (int k = 0; k < kFrames; ++k) {
      Image frame;
      renderVideoFrame(renderer, syntheticFrame(k, kFrames), smallSpec(), frame);
      encoder.writeFrame(frame);
      stills_->push_back(std::move(frame));
    }
    encoder.finish();
  }
  static void TearDownTestSuite() {
    delete stills_;
    delete scratch_;
  }
  static std::string video() { return scratch_->file("runup.mp4"); }
  static ScratchFolder* scratch_;
  static std::vector<Image>* stills_;
};
ScratchFolder* VideoEncoderTest::scratch_ = nullptr;
std::vector<Image>* VideoEncoderTest::stills_ = nullptr;

// (The file's properties are checked in one test and the decoded pictures in another, so
// the video is encoded twice, not once per property: ctest runs each test in a process.)
TEST_F(VideoEncoderTest, FfprobeReadsH264Yuv420pBt709ThirtyFramesInOneSecond) {
  auto p = probeVideo(video());
  EXPECT_EQ(p["codec_name"], "h264");
  EXPECT_EQ(p["pix_fmt"], "yuv420p");
  EXPECT_EQ(p["color_space"], "bt709");
  EXPECT_EQ(p["color_primaries"], "bt709");
  EXPECT_EQ(p["color_transfer"], "bt709");
  EXPECT_EQ(p["color_range"], "tv");  // limited range, 16..235
  EXPECT_EQ(p["width"], std::to_string(kWidth));
  EXPECT_EQ(p["height"], std::to_string(kHeight));
  EXPECT_EQ(p["nb_read_frames"], std::to_string(kFrames));
  EXPECT_EQ(p["r_frame_rate"], "30/1");
  // Constant frame rate: 30 frames at 30 fps last 1 s (the container's time base is
  // 1/15360 s or finer, so the last frame's duration is exact to well below 1 ms).
  EXPECT_NEAR(std::stod(p["duration"]), double(kFrames) / kFps, 1e-3);

  // +faststart: the moov box (the index) comes before the mdat box (the frames).
  const auto boxes = topLevelBoxes(video());
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov"), mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  ASSERT_NE(moov, boxes.end());
  ASSERT_NE(mdat, boxes.end());
  EXPECT_LT(moov - boxes.begin(), mdat - boxes.begin());
  EXPECT_EQ(boxes.front(), "ftyp");

  // x264 writes its settings into the stream as an SEI text ("... crf=18.0 ...");
  // the veryfast preset is the one with subme=2, ref=1 and rc_lookahead=10 (x264 --fullhelp).
  std::ifstream in(video(), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("crf=18.0"), std::string::npos);
  EXPECT_NE(bytes.find(" subme=2 "), std::string::npos);
  EXPECT_NE(bytes.find(" ref=1 "), std::string::npos);
  EXPECT_NE(bytes.find(" rc_lookahead=10 "), std::string::npos);
  EXPECT_NE(bytes.find(" threads=1 "), std::string::npos);
}

TEST_F(VideoEncoderTest, DecodedFramesChangeOverTimeAndEqualTheirStills) {
  const Image first = decodeFrame(video(), 0, scratch_->file("first.png"));
  const Image last = decodeFrame(video(), kFrames - 1, scratch_->file("last.png"));
  const double change = rootMeanSquareDifference(first, last);
  const double lastError = rootMeanSquareDifference(last, stills_->back());
  std::printf("rmse first vs last decoded frame %.2f, last decoded vs its still %.2f\n", change, lastError);
  // The synthetic run-up grows its orbits and waterfall and turns the film's minimum gap by
  // 90 degrees (SyntheticData.h): far more change than the codec's error.
  EXPECT_GT(change, 5 * lastError);

  // One decoded frame against the still PNG of its snapshot.
  const int k = kFrames / 2;
  const Image decoded = decodeFrame(video(), k, scratch_->file("middle.png"));
  ASSERT_EQ(decoded.width, kWidth);
  ASSERT_EQ(decoded.height, kHeight);
  const Image& still = (*stills_)[k];
  // The tolerance has two parts, neither taken from this encoder:
  // 1. 4:2:0 itself: the still through yuv420p and back by FFmpeg's own scaler, no codec.
  //    Thin coloured lines and text on white lose half their chroma resolution each way;
  //    this is the floor any yuv420p video of the frame has.
  writePng(scratch_->file("still.png"), still);
  const Image subsampled = test::chromaRoundTrip420(scratch_->file("still.png"), scratch_->file("still420.png"));
  const double floor420 = rootMeanSquareDifference(subsampled, still);
  // 2. x264's quantisation at CRF 18: at least 38 dB PSNR, i.e. rmse <= 255 * 10^(-38/20)
  //    = 3.2 levels (CRF 18 is the usual "visually lossless" setting; 38 dB is the low end
  //    of what it gives on sharp-edged graphics at this small size, natural video gets
  //    40-45 dB; at 1080p ffmpeg's psnr filter gives 48 dB for these frames).
  const double codecBudget = 255 * std::pow(10.0, -38.0 / 20.0);
  const double codec = rootMeanSquareDifference(decoded, subsampled);
  const double same = rootMeanSquareDifference(decoded, still);
  const double neighbour = rootMeanSquareDifference(decoded, (*stills_)[k + 1]);
  std::printf("frame %d: rmse 4:2:0 alone %.2f, codec alone %.2f (budget %.2f), decoded vs still %.2f "
              "(tolerance %.2f), vs the next still %.2f\n",
              k, floor420, codec, codecBudget, same, std::hypot(floor420, codecBudget), neighbour);
  EXPECT_LT(codec, codecBudget);
  // Independent errors add in squares.
  EXPECT_LT(same, std::hypot(floor420, codecBudget));
  // And it is this frame, not its neighbour: the frames are in order.
  EXPECT_LT(same, 0.5 * neighbour);
}

TEST_F(VideoEncoderTest, UnfinishedEncoderFinalisesInItsDestructor) {
  const std::string path = scratch_->file("interrupted.mp4");
  {
    VideoEncoder encoder(path);
    encoder.begin(kWidth, kHeight, kFps);
    for (int k = 0; k < 7; ++k) encoder.writeFrame((*stills_)[k]);
    // no finish(): as when a run ends by an exception
  }
  auto p = probeVideo(path);
  EXPECT_EQ(p["codec_name"], "h264");
  EXPECT_EQ(p["nb_read_frames"], "7");
}

TEST(VideoEncoderInput, OddSizeIsAnInputError) {
  ScratchFolder scratch("video-odd");
  VideoEncoder encoder(scratch.file("odd.mp4"));
  try {
    encoder.begin(1919, 1080, 30);
    FAIL() << "an odd width was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--size 1919x1080: width and height must be even (yuv420p)");
  }
  EXPECT_THROW(VideoEncoder(scratch.file("odd2.mp4")).begin(640, 361, 30), InputError);
}

TEST(VideoEncoderInput, BadCrfPresetOrFolderAreInputErrors) {
  EXPECT_THROW(VideoEncoder("x.mp4", {52, "medium", 0}), InputError);
  EXPECT_THROW(VideoEncoder("x.mp4", {18, "warp", 0}), InputError);
  EXPECT_THROW(VideoEncoder("/nonexistent/folder/x.mp4").begin(64, 64, 30), InputError);
}

}  // namespace
}  // namespace rotorsim
