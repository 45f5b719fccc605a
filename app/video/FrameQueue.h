#pragma once
// The bounded blocking queue between the simulation thread (producer) and the render
// thread (consumer). push() waits while the queue is full, so no frame is ever dropped and
// a slow renderer slows the simulation down instead (back-pressure); pop() waits while it
// is empty. close() ends it: waiting threads wake, push() refuses, pop() still hands out
// what was queued and then reports the end. The waits are counted, so a progress line can
// say which side is the bottleneck.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace rotorsim {

struct FrameQueueCounters {
  long pushed = 0, popped = 0;
  long producerWaits = 0;  // pushes that found the queue full and waited
  long consumerWaits = 0;  // pops that found the queue empty and waited
};

template <class T>
class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity) {
    if (capacity < 1) throw std::invalid_argument("FrameQueue: capacity must be >= 1");
  }

  // Waits for room. False (and `item` untouched) if the queue is closed.
  bool push(T&& item) {
    std::unique_lock lock(mutex_);
    if (!closed_ && items_.size() >= capacity_) {
      ++counters_.producerWaits;
      notFull_.wait(lock, [&] { return closed_ || items_.size() < capacity_; });
    }
    if (closed_) return false;
    items_.push_back(std::move(item));
    ++counters_.pushed;
    notEmpty_.notify_one();
    return true;
  }

  // Waits for an item; nullopt once the queue is closed and empty.
  std::optional<T> pop() {
    std::unique_lock lock(mutex_);
    if (!closed_ && items_.empty()) {
      ++counters_.consumerWaits;
      notEmpty_.wait(lock, [&] { return closed_ || !items_.empty(); });
    }
    if (items_.empty()) return std::nullopt;
    std::optional<T> item(std::move(items_.front()));
    items_.pop_front();
    ++counters_.popped;
    notFull_.notify_one();
    return item;
  }

  // No more pushes; items already queued can still be popped.
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    notFull_.notify_all();
    notEmpty_.notify_all();
  }

  bool closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return items_.size();
  }
  std::size_t capacity() const { return capacity_; }
  FrameQueueCounters counters() const {
    std::lock_guard lock(mutex_);
    return counters_;
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable notFull_, notEmpty_;
  std::deque<T> items_;
  bool closed_ = false;
  FrameQueueCounters counters_;
};

}  // namespace rotorsim
