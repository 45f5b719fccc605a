#pragma once
// The render thread of `rotorsim run --video` and `rotorsim render --video`: the producer
// (the simulation thread) push()es a FrameSnapshot at every frame instant of simulated
// time into a bounded FrameQueue; the render thread, with a Renderer (and so a GL context)
// of its own, draws each snapshot's figure and overlay (render/video/VideoFrame.h) and
// hands the image to the FrameSink (MP4 or PNG sequence), in order. A full queue makes the
// producer wait, so no frame is ever dropped.
//
// ImGui's current-context pointer is process-wide (render/Renderer.h): while a pipeline
// runs, no other thread may draw text with a Renderer of its own.
#include <chrono>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/video/FrameQueue.h"
#include "app/video/FrameSnapshot.h"
#include "render/OffscreenContext.h"
#include "render/video/FrameSink.h"

namespace rotorsim {

struct VideoPipelineOptions {
  int width = 1920, height = 1080;  // [px], even
  int fps = 30;                     // [1/s]
  std::size_t queueCapacity = 4;    // snapshots in flight; bounds the memory they take
  ContextBackend backend = ContextBackend::Auto;
  // Tests: an extra sleep per frame on the render thread, to make the renderer slower
  // than the producer (back-pressure). 0 in use.
  std::chrono::milliseconds artificialDelay{0};
};

struct VideoProgress {
  long pushed = 0;    // snapshots accepted from the producer
  long rendered = 0;  // frames drawn
  long encoded = 0;   // frames handed to the sink and written
  long queued = 0;    // snapshots waiting
  long producerWaits = 0, consumerWaits = 0;  // FrameQueueCounters
  double renderMsMedian = 0;  // median wall time per frame: scene + GL + read-back [ms]
  double encodeMsMedian = 0;  // median wall time per writeFrame [ms]
};

// "video 120/600 frames (rendered 118, encoded 117), render 41.2 ms/frame, encode 12.0 ms/frame,
// simulation waited 3x for the renderer"; total <= 0: no "/600".
std::string formatVideoProgress(const VideoProgress& progress, long totalFrames);

class VideoPipeline {
 public:
  // Calls sink->begin(width, height, fps) on the calling thread, so an odd size or an
  // unwritable file is an InputError here, before anything is simulated; then starts the
  // render thread.
  VideoPipeline(std::unique_ptr<FrameSink> sink, const VideoPipelineOptions& options);
  // Aborts (finalising the file) if neither finish() nor abort() was called.
  ~VideoPipeline();
  VideoPipeline(const VideoPipeline&) = delete;
  VideoPipeline& operator=(const VideoPipeline&) = delete;

  // Waits while the queue is full. False after abort()/finish() (the snapshot is not
  // taken). If the render thread has failed, rethrows its exception.
  bool push(FrameSnapshot&& snapshot);
  // Renders what is queued, closes the sink (a complete, playable file) and joins the
  // thread. Rethrows a failure of the render thread (the frames before it are in the file).
  void finish();
  // Ctrl-C or a simulation failure: no more pushes; the frames already queued are still
  // rendered, then the sink is finalised so the file plays. Never throws; a render-thread
  // failure is kept in failure().
  void abort(const std::string& reason);

  VideoProgress progress() const;
  const std::string& abortReason() const { return abortReason_; }
  // The render thread's error message, empty if none.
  std::string failure() const;
  const FrameSink& sink() const { return *sink_; }

 private:
  void renderLoop();
  void stop();  // close, join, finalise the sink once

  std::unique_ptr<FrameSink> sink_;
  VideoPipelineOptions options_;
  FrameQueue<FrameSnapshot> queue_;
  mutable std::mutex statsMutex_;
  std::vector<double> renderMs_, encodeMs_;
  long rendered_ = 0, encoded_ = 0;
  std::exception_ptr error_;
  std::string errorMessage_;
  std::string abortReason_;
  bool stopped_ = false;
  std::thread thread_;
};

}  // namespace rotorsim
