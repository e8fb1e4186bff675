// A bounded first-in first-out queue between one producer that must not be held up (a sensor
// loop) and one consumer that may stall (a DDS writer). The producer chooses per push whether a
// full queue drops the item (try_push: it never waits) or makes it wait for room (push).
// close() ends the stream: the consumer still gets everything queued before it.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

namespace grindid::app {

template <class T>
class BoundedQueue {
 public:
  // Throws std::invalid_argument for a capacity of 0 (nothing could ever be queued).
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity) {
    if (capacity_ == 0) throw std::invalid_argument("a bounded queue needs a capacity of >= 1");
  }

  // Queues item unless the queue is full or closed; never waits. False: item was not queued
  // (counting it is the caller's job).
  bool try_push(T item) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (closed_ || items_.size() >= capacity_) return false;
      items_.push_back(std::move(item));
    }
    not_empty_.notify_one();
    return true;
  }

  // Queues item, waiting for room as long as keep_waiting says so (polled every poll, so the
  // wait ends promptly on a stop). False when it was not queued: stopped, or the queue closed.
  bool push(T item, const std::function<bool()>& keep_waiting,
            std::chrono::milliseconds poll = std::chrono::milliseconds(20)) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!closed_ && items_.size() >= capacity_) {
        if (keep_waiting && !keep_waiting()) return false;
        not_full_.wait_for(lock, poll);
      }
      if (closed_) return false;
      items_.push_back(std::move(item));
    }
    not_empty_.notify_one();
    return true;
  }

  // The oldest item, waiting up to timeout for one; nullopt when none came (see done()).
  std::optional<T> pop(std::chrono::milliseconds timeout) {
    std::optional<T> item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (!not_empty_.wait_for(lock, timeout, [this] { return closed_ || !items_.empty(); })) {
        return item;
      }
      if (items_.empty()) return item;
      item = std::move(items_.front());
      items_.pop_front();
    }
    not_full_.notify_one();
    return item;
  }

  // Moves the oldest items, up to max, into out (appended), waiting up to timeout for the first;
  // never waits for more. Returns how many were moved (0: none came, see done()).
  std::size_t pop_some(std::vector<T>& out, std::size_t max, std::chrono::milliseconds timeout) {
    std::size_t moved = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (!not_empty_.wait_for(lock, timeout, [this] { return closed_ || !items_.empty(); })) {
        return 0;
      }
      while (moved < max && !items_.empty()) {
        out.push_back(std::move(items_.front()));
        items_.pop_front();
        ++moved;
      }
    }
    if (moved > 0) not_full_.notify_all();
    return moved;
  }

  // No more pushes; what is queued stays for pop.
  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    not_empty_.notify_all();
    not_full_.notify_all();
  }

  // Closed and everything popped: the consumer can end.
  bool done() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return closed_ && items_.empty();
  }

  // Removes what is still queued; returns how many items that was.
  std::size_t clear() {
    std::size_t removed = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      removed = items_.size();
      items_.clear();
    }
    not_full_.notify_all();
    return removed;
  }

  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_.size();
  }
  std::size_t capacity() const { return capacity_; }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable not_empty_;
  std::condition_variable not_full_;
  std::deque<T> items_;
  bool closed_ = false;
};

}  // namespace grindid::app
