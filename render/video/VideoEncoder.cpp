#include "render/video/VideoEncoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/InputError.h"

namespace rotorsim {

namespace {

std::string ffmpegError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

void check(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error("video encoder: " + what + ": " + ffmpegError(code));
}

const char* const kPresets[] = {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                                "slow",      "slower",    "veryslow", "placebo", nullptr};

}  // namespace

const char* const* x264PresetNames() { return kPresets; }

void checkVideoEncoderOptions(const VideoEncoderOptions& o) {
  if (!(o.crf >= 0 && o.crf <= 51)) {
    char b[64];
    std::snprintf(b, sizeof b, "%g", o.crf);
    throw InputError(std::string("--crf = ") + b + ": must be in [0, 51] (x264 constant rate factor)");
  }
  std::string names;
  for (const char* const* p = kPresets; *p; ++p) {
    if (o.preset == *p) return;
    names += (names.empty() ? "" : ", ") + std::string(*p);
  }
  throw InputError("--preset = " + o.preset + ": must be one of " + names);
}

void checkEvenVideoSize(int width, int height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0) throw InputError("--size " + size + ": width and height must be > 0 [px]");
  if (width % 2 || height % 2) throw InputError("--size " + size + ": width and height must be even (yuv420p)");
}

// Everything FFmpeg allocates for one file, freed in reverse order.
struct VideoEncoder::Codec {
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;

  ~Codec() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(scaler);
    avcodec_free_context(&encoder);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // Sends one frame (nullptr: end of stream) and writes every packet the encoder returns.
  void encode(const AVFrame* f) {
    check(avcodec_send_frame(encoder, f), "sending a frame to libx264");
    for (;;) {
      const int r = avcodec_receive_packet(encoder, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "receiving a packet from libx264");
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "writing a packet");  // unrefs the packet
    }
  }
};

VideoEncoder::VideoEncoder(std::string path, VideoEncoderOptions options)
    : path_(std::move(path)), options_(std::move(options)) {
  checkVideoEncoderOptions(options_);
}

VideoEncoder::~VideoEncoder() {
  try {
    finish();
  } catch (...) {
    // The file stays as far as it got; nothing else can be done while unwinding.
  }
}

void VideoEncoder::begin(int width, int height, int fps) {
  if (codec_) throw std::logic_error("VideoEncoder::begin called twice");
  checkEvenVideoSize(width, height);
  if (fps < 1 || fps > 1000) throw InputError("--fps = " + std::to_string(fps) + ": must be in [1, 1000] [1/s]");
  // libx264 and the muxer report at "info" level on stderr (cpu flags, statistics), which
  // would tear the progress line; warnings and errors still show. The level is process-wide.
  av_log_set_level(AV_LOG_WARNING);

  auto c = std::make_unique<Codec>();
  check(avformat_alloc_output_context2(&c->format, nullptr, "mp4", path_.c_str()), "mp4 muxer");
  const AVCodec* x264 = avcodec_find_encoder_by_name("libx264");
  if (!x264) throw std::runtime_error("video encoder: this FFmpeg has no libx264 encoder");
  c->encoder = avcodec_alloc_context3(x264);
  if (!c->encoder) throw std::runtime_error("video encoder: out of memory");
  AVCodecContext* e = c->encoder;
  e->width = width;
  e->height = height;
  e->pix_fmt = AV_PIX_FMT_YUV420P;
  e->time_base = AVRational{1, fps};  // pts = frame index
  e->framerate = AVRational{fps, 1};
  e->sample_aspect_ratio = AVRational{1, 1};
  e->color_primaries = AVCOL_PRI_BT709;
  e->color_trc = AVCOL_TRC_BT709;
  e->colorspace = AVCOL_SPC_BT709;
  e->color_range = AVCOL_RANGE_MPEG;
  e->chroma_sample_location = AVCHROMA_LOC_LEFT;  // H.264's default siting; swscale below matches
  e->thread_count = options_.threads;
  if (c->format->oformat->flags & AVFMT_GLOBALHEADER) e->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  check(av_opt_set(e->priv_data, "preset", options_.preset.c_str(), 0), "x264 preset " + options_.preset);
  check(av_opt_set_double(e->priv_data, "crf", options_.crf, 0), "x264 crf");
  check(avcodec_open2(e, x264, nullptr), "opening libx264");

  c->stream = avformat_new_stream(c->format, nullptr);
  if (!c->stream) throw std::runtime_error("video encoder: cannot add a stream");
  c->stream->time_base = e->time_base;
  c->stream->avg_frame_rate = e->framerate;
  check(avcodec_parameters_from_context(c->stream->codecpar, e), "stream parameters");

  if (const int r = avio_open(&c->format->pb, path_.c_str(), AVIO_FLAG_WRITE); r < 0)
    throw InputError("--video " + path_ + ": cannot create (" + ffmpegError(r) + ")");
  AVDictionary* muxerOptions = nullptr;
  av_dict_set(&muxerOptions, "movflags", "+faststart", 0);
  const int r = avformat_write_header(c->format, &muxerOptions);
  av_dict_free(&muxerOptions);
  check(r, "writing the mp4 header");

  // RGBA (full range) -> yuv420p, limited range, BT.709 matrix, chroma sited left
  // (horizontal position 0) and vertically between the two rows (128/256), as tagged above.
  c->scaler = sws_alloc_context();
  if (!c->scaler) throw std::runtime_error("video encoder: out of memory");
  auto setInt = [&](const char* key, std::int64_t v) { check(av_opt_set_int(c->scaler, key, v, 0), key); };
  setInt("srcw", width);
  setInt("srch", height);
  setInt("src_format", AV_PIX_FMT_RGBA);
  setInt("dstw", width);
  setInt("dsth", height);
  setInt("dst_format", AV_PIX_FMT_YUV420P);
  setInt("sws_flags", SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP);
  setInt("dst_h_chr_pos", 0);
  setInt("dst_v_chr_pos", 128);
  check(sws_init_context(c->scaler, nullptr, nullptr), "swscale");
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  check(sws_setColorspaceDetails(c->scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16), "swscale BT.709");

  c->frame = av_frame_alloc();
  c->packet = av_packet_alloc();
  if (!c->frame || !c->packet) throw std::runtime_error("video encoder: out of memory");
  c->frame->format = AV_PIX_FMT_YUV420P;
  c->frame->width = width;
  c->frame->height = height;
  c->frame->color_primaries = e->color_primaries;
  c->frame->color_trc = e->color_trc;
  c->frame->colorspace = e->colorspace;
  c->frame->color_range = e->color_range;
  check(av_frame_get_buffer(c->frame, 0), "frame buffer");
  codec_ = std::move(c);
}

void VideoEncoder::writeFrame(const Image& image) {
  if (!codec_ || finished_) throw std::logic_error("VideoEncoder::writeFrame outside begin() .. finish()");
  Codec& c = *codec_;
  if (image.width != c.encoder->width || image.height != c.encoder->height)
    throw std::invalid_argument("VideoEncoder: frame of " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + ", the video is " + std::to_string(c.encoder->width) +
                                "x" + std::to_string(c.encoder->height));
  // The encoder may still hold the previous picture (lookahead): get a buffer of our own.
  check(av_frame_make_writable(c.frame), "frame buffer");
  // Both rasters are top-down, so no flip.
  const std::uint8_t* src[1] = {image.rgba.data()};
  const int srcStride[1] = {4 * image.width};
  sws_scale(c.scaler, src, srcStride, 0, image.height, c.frame->data, c.frame->linesize);
  c.frame->pts = frames_;
  c.encode(c.frame);
  ++frames_;
}

void VideoEncoder::finish() {
  if (!codec_ || finished_) return;
  finished_ = true;  // even if the flush fails: never try twice
  Codec& c = *codec_;
  c.encode(nullptr);  // drain libx264's lookahead
  check(av_write_trailer(c.format), "writing the mp4 index");
  check(avio_closep(&c.format->pb), "closing " + path_);
}

}  // namespace rotorsim
