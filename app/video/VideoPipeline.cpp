#include "app/video/VideoPipeline.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "render/Renderer.h"
#include "render/video/VideoFrame.h"

namespace rotorsim {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t n = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + n, v.end());
  if (v.size() % 2) return v[n];
  return 0.5 * (v[n] + *std::max_element(v.begin(), v.begin() + n));
}

double millisecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string formatVideoProgress(const VideoProgress& p, long total) {
  char b[256];
  char of[32] = "";
  if (total > 0) std::snprintf(of, sizeof of, "/%ld", total);
  std::snprintf(b, sizeof b, "video %ld%s frames (rendered %ld, encoded %ld), render %.1f ms/frame, encode %.1f ms/frame",
                p.pushed, of, p.rendered, p.encoded, p.renderMsMedian, p.encodeMsMedian);
  std::string s = b;
  if (p.producerWaits > 0) s += ", simulation waited " + std::to_string(p.producerWaits) + "x for the renderer";
  return s;
}

VideoPipeline::VideoPipeline(std::unique_ptr<FrameSink> sink, const VideoPipelineOptions& options)
    : sink_(std::move(sink)), options_(options), queue_(options.queueCapacity) {
  if (!sink_) throw std::invalid_argument("VideoPipeline: no sink");
  sink_->begin(options_.width, options_.height, options_.fps);
  thread_ = std::thread([this] { renderLoop(); });
}

VideoPipeline::~VideoPipeline() { abort("the video pipeline was destroyed before finish()"); }

void VideoPipeline::renderLoop() {
  try {
    // Made here: the GL context belongs to this thread.
    Renderer renderer(options_.backend, 1);
    Image image;
    while (std::optional<FrameSnapshot> s = queue_.pop()) {
      const auto t0 = std::chrono::steady_clock::now();
      VideoFrameSpec spec;
      spec.width = options_.width;
      spec.height = options_.height;
      spec.figure = s->figure;
      spec.startSpeed = s->startSpeed;
      spec.endSpeed = s->endSpeed;
      renderVideoFrame(renderer, s->data, spec, image);
      if (options_.artificialDelay.count() > 0) std::this_thread::sleep_for(options_.artificialDelay);
      const double renderMs = millisecondsSince(t0);
      {
        std::lock_guard lock(statsMutex_);
        ++rendered_;
        renderMs_.push_back(renderMs);
      }
      const auto t1 = std::chrono::steady_clock::now();
      sink_->writeFrame(image);
      const double encodeMs = millisecondsSince(t1);
      std::lock_guard lock(statsMutex_);
      ++encoded_;
      encodeMs_.push_back(encodeMs);
    }
  } catch (const std::exception& e) {
    std::lock_guard lock(statsMutex_);
    error_ = std::current_exception();
    errorMessage_ = e.what();
  } catch (...) {
    std::lock_guard lock(statsMutex_);
    error_ = std::current_exception();
    errorMessage_ = "unknown error";
  }
  // Unblocks a producer waiting on a full queue after a failure.
  queue_.close();
}

bool VideoPipeline::push(FrameSnapshot&& snapshot) {
  const bool taken = queue_.push(std::move(snapshot));
  if (!taken) {
    std::lock_guard lock(statsMutex_);
    if (error_) std::rethrow_exception(error_);
  }
  return taken;
}

void VideoPipeline::stop() {
  if (stopped_) return;
  stopped_ = true;
  queue_.close();
  if (thread_.joinable()) thread_.join();
  sink_->finish();
}

void VideoPipeline::finish() {
  std::exception_ptr error;
  stop();
  {
    std::lock_guard lock(statsMutex_);
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

void VideoPipeline::abort(const std::string& reason) {
  if (!stopped_ && abortReason_.empty()) abortReason_ = reason;
  try {
    stop();
  } catch (const std::exception& e) {
    std::lock_guard lock(statsMutex_);
    if (errorMessage_.empty()) errorMessage_ = e.what();
  }
}

std::string VideoPipeline::failure() const {
  std::lock_guard lock(statsMutex_);
  return errorMessage_;
}

VideoProgress VideoPipeline::progress() const {
  VideoProgress p;
  const FrameQueueCounters q = queue_.counters();
  p.pushed = q.pushed;
  p.queued = long(q.pushed - q.popped);
  p.producerWaits = q.producerWaits;
  p.consumerWaits = q.consumerWaits;
  std::lock_guard lock(statsMutex_);
  p.rendered = rendered_;
  p.encoded = encoded_;
  p.renderMsMedian = median(renderMs_);
  p.encodeMsMedian = median(encodeMs_);
  return p;
}

}  // namespace rotorsim
