// Hand-over structures between threads (one producer thread, one or more consumers).
//
// LatestValueMailbox: the consumer only ever wants the newest sample (odometry, scans, tracks).
// BoundedQueue: every sample matters (goals, cancel requests) but memory stays bounded; when
// full the oldest entry is dropped and counted, so a flooding publisher cannot grow memory.
//
// Both hold their mutex only for a move or copy of one value: never while the consumer works
// on it. The planning loop copies a snapshot out and releases the lock immediately.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <utility>

namespace coopnav {

template <typename T>
class LatestValueMailbox {
 public:
  // Replaces the stored value. Thread safe.
  void Put(T value) {
    std::lock_guard<std::mutex> lock(mutex_);
    value_ = std::move(value);
    ++sequence_;
  }

  // Copies the newest value into *out if it is newer than *last_sequence; returns whether it
  // did. Lets a consumer reuse its own buffer (no allocation when capacities already fit).
  bool CopyIfNewer(uint64_t* last_sequence, T* out) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!value_ || sequence_ == *last_sequence) return false;
    *out = *value_;
    *last_sequence = sequence_;
    return true;
  }

  // The newest value, if any was ever put.
  std::optional<T> Latest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return value_;
  }

  // Number of values ever put (0 = never).
  uint64_t sequence() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return sequence_;
  }

 private:
  mutable std::mutex mutex_;
  std::optional<T> value_;  // guarded by mutex_
  uint64_t sequence_ = 0;   // guarded by mutex_
};

template <typename T>
class BoundedQueue {
 public:
  explicit BoundedQueue(size_t capacity) : capacity_(capacity) {}

  // Appends; if full, drops the oldest entry first. Returns false when something was dropped.
  bool Push(T value) {
    std::lock_guard<std::mutex> lock(mutex_);
    bool kept_all = true;
    if (queue_.size() >= capacity_) {
      queue_.pop_front();
      ++dropped_;
      kept_all = false;
    }
    queue_.push_back(std::move(value));
    return kept_all;
  }

  std::optional<T> TryPop() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return std::nullopt;
    T v = std::move(queue_.front());
    queue_.pop_front();
    return v;
  }

  size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return queue_.size();
  }
  uint64_t dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }
  size_t capacity() const { return capacity_; }

 private:
  const size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<T> queue_;   // guarded by mutex_
  uint64_t dropped_ = 0;  // guarded by mutex_
};

}  // namespace coopnav
