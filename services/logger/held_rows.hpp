// Rows from a participant other than their stream's owner, held while the owner's writer is
// still matched. An estimator (or source) killed and restarted at once is a new participant
// whose predecessor the lease has not dropped yet (1.5 s, qos.xml); origin_filter.hpp refuses
// another participant while the owner lives (a forger must not write into a live stream), so the
// restarted process's first answers, taken from the reader, were refused for good. Held here,
// they are decided once the owner is gone (then they are the takeover's) or after max_hold (the
// owner still lives: a forger's rows, refused and counted as before). Bounded: a full hold
// leaves the row to be refused. Only rows sent within max_hold of the owner's departure can
// enter a stream this way, which the takeover rule allowed a moment later anyway.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

#include "grindid/dds/stream_origin.hpp"

namespace grindid::logger {

template <class Msg>
class HeldRows {
 public:
  using Clock = std::chrono::steady_clock;
  struct Entry {
    Msg msg;
    dds::WriterId writer;
    Clock::time_point held_at;
  };

  HeldRows(std::size_t capacity, std::chrono::milliseconds max_hold)
      : capacity_(capacity), max_hold_(max_hold) {}

  // False when the hold is full (counted): the caller refuses the row instead.
  bool hold(const Msg& msg, const dds::WriterId& writer, Clock::time_point now) {
    if (entries_.size() >= capacity_) {
      ++overflowed_;
      return false;
    }
    entries_.push_back(Entry{msg, writer, now});
    return true;
  }

  // Hands decide() every entry, in arrival order, that can be decided now: its owner is gone
  // (still_waiting(entry) false) or it was held max_hold. Keeps the others, in order.
  template <class StillWaiting, class Decide>
  void release(Clock::time_point now, const StillWaiting& still_waiting, const Decide& decide) {
    std::deque<Entry> kept;
    for (auto& entry : entries_) {
      if (now - entry.held_at < max_hold_ && still_waiting(entry)) {
        kept.push_back(std::move(entry));
      } else {
        decide(entry);
      }
    }
    entries_.swap(kept);
  }

  std::size_t size() const { return entries_.size(); }
  std::uint64_t overflowed() const { return overflowed_; }

 private:
  std::size_t capacity_;
  std::chrono::milliseconds max_hold_;
  std::deque<Entry> entries_;
  std::uint64_t overflowed_ = 0;
};

}  // namespace grindid::logger
