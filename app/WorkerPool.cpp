#include "app/WorkerPool.h"

#include <chrono>

namespace rotorsim::app {

WorkerPool::WorkerPool(int workers) {
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::drain() {
  for (int i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) task_(context_, i);
}

void WorkerPool::work() {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain();
    {
      std::lock_guard lock(mutex_);
      if (--active_ == 0) finished_.notify_one();
    }
  }
}

void WorkerPool::run(int n, Task task, void* context) {
  const auto t0 = std::chrono::steady_clock::now();
  if (threads_.empty() || n <= 1) {
    for (int i = 0; i < n; ++i) task(context, i);
  } else {
    {
      std::lock_guard lock(mutex_);
      task_ = task;
      context_ = context;
      count_ = n;
      next_.store(0);
      active_ = static_cast<int>(threads_.size());
      ++generation_;
    }
    wake_.notify_all();
    drain();
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [&] { return active_ == 0; });
  }
  busy_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace rotorsim::app
