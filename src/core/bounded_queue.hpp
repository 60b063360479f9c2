#pragma once
// A bounded first-in first-out queue between two threads: push blocks while it is full,
// pop while it is empty. close() ends it: pop then drains what is left and returns nothing,
// push refuses (returns false), and neither blocks any more. abort() ends it at once: what is
// queued is dropped and pop returns nothing too. The time each side spent blocked is summed.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

#include "core/clock.hpp"

namespace mg {

template <class T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

  // False when the queue was closed or aborted (the item is dropped).
  bool push(T item) {
    {
      std::unique_lock lock(mutex_);
      const auto t0 = WallClock::now();
      not_full_.wait(lock, [&] { return items_.size() < capacity_ || closed_; });
      push_wait_s_ += seconds_since(t0);
      if (closed_) return false;
      items_.push_back(std::move(item));
    }
    not_empty_.notify_one();
    return true;
  }

  // The next item; empty once the queue is closed and drained, or aborted.
  std::optional<T> pop() {
    std::optional<T> out;
    {
      std::unique_lock lock(mutex_);
      const auto t0 = WallClock::now();
      not_empty_.wait(lock, [&] { return !items_.empty() || closed_; });
      pop_wait_s_ += seconds_since(t0);
      if (items_.empty()) return out;
      out.emplace(std::move(items_.front()));
      items_.pop_front();
    }
    not_full_.notify_one();
    return out;
  }

  void close() { end(false); }
  void abort() { end(true); }

  // Seconds push() and pop() spent waiting so far (for a full and an empty queue).
  double push_wait_s() const {
    std::lock_guard lock(mutex_);
    return push_wait_s_;
  }
  double pop_wait_s() const {
    std::lock_guard lock(mutex_);
    return pop_wait_s_;
  }

 private:
  void end(bool drop) {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
      if (drop) items_.clear();
    }
    not_full_.notify_all();
    not_empty_.notify_all();
  }

  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
  std::deque<T> items_;
  bool closed_ = false;
  double push_wait_s_ = 0, pop_wait_s_ = 0;
};

}  // namespace mg
