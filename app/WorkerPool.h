#pragma once
// Runs the run-up's per-bearing film solves on worker threads (core/runup/ParallelFor.h):
// the calling thread takes part, so with one worker two bearings are solved side by side on
// the machine's two cores. Tasks are handed out by an atomic counter; each writes only its
// own bearing's results, so the outcome is the same whichever thread runs which task.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "core/runup/ParallelFor.h"

namespace rotorsim::app {

class WorkerPool final : public ParallelFor {
 public:
  explicit WorkerPool(int workers);  // 0: everything on the calling thread
  ~WorkerPool() override;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void run(int n, Task task, void* context) override;
  double busySeconds() const { return busy_; }  // wall time inside run() [s]

 private:
  void work();
  void drain();

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  Task task_ = nullptr;
  void* context_ = nullptr;
  int count_ = 0, active_ = 0;
  std::atomic<int> next_{0};
  long generation_ = 0;
  bool stop_ = false;
  double busy_ = 0.0;
};

}  // namespace rotorsim::app
