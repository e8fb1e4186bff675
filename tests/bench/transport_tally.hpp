// What the transport benchmark's two sides count and print, for every wire type it measures:
//  - ArrivalTally (reader): per sample its one-way latency and whether its seq came before, so a
//    lost or duplicated sample shows; the receive rate from the first to the last arrival;
//  - AckWindow (writer): at full speed, waits for every reader's acknowledgements every half
//    history, as grindid-acquisition does at --speed 0, so a KEEP_LAST history never overwrites
//    a sample a reader has not got (the figure is then the reliable throughput, nothing lost).
// stamp_s is CLOCK_MONOTONIC (std::steady_clock): common to every process of one host.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <vector>

#include "latency_percentile.hpp"

namespace grindid::bench {

using Clock = std::chrono::steady_clock;

inline double now_s() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

class ArrivalTally {
 public:
  explicit ArrivalTally(std::size_t expected) : expected_(expected), seen_(expected, false) {
    latencies_.reserve(expected);
  }

  // Any thread; stamp_s is the writer's now_s() when it wrote the sample.
  void add(std::uint64_t seq, double stamp_s) {
    const double t = now_s();
    const std::lock_guard<std::mutex> lock(mutex_);
    if (received_ == 0) first_ = t;
    last_ = t;
    ++received_;
    latencies_.push_back(t - stamp_s);
    if (seq >= seen_.size() || seen_[seq]) {
      ++unexpected_;  // a duplicate or a seq the writer never sends
      return;
    }
    seen_[seq] = true;
    ++unique_;
  }

  bool complete() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return unique_ >= expected_;
  }

  // One line the scripts parse; returns the exit status (0: every sample exactly once).
  int print() {
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t n = latencies_.size();
    if (n == 0) {
      std::printf("received 0 samples, lost %zu\n", expected_);
      return 1;
    }
    std::sort(latencies_.begin(), latencies_.end());
    const auto pct = [&](double p) { return sorted_percentile(latencies_, p) * 1e6; };
    std::printf(
        "received %zu samples, lost %zu, duplicates %zu, %.0f samples/s, latency us: p50 %.0f "
        "p90 %.0f p99 %.0f max %.0f\n",
        n, expected_ - unique_, unexpected_,
        n > 1 ? static_cast<double>(n - 1) / (last_ - first_) : 0.0, pct(0.5), pct(0.9), pct(0.99),
        latencies_.back() * 1e6);
    return unique_ == expected_ && unexpected_ == 0 ? 0 : 1;
  }

 private:
  mutable std::mutex mutex_;
  std::size_t expected_;
  std::vector<bool> seen_;
  std::vector<double> latencies_;
  std::size_t received_ = 0, unique_ = 0, unexpected_ = 0;
  double first_ = 0.0, last_ = 0.0;
};

// Waits for every reader's acknowledgements after each `window` writes (0: never).
template <class WaitForAcks>
class AckWindow {
 public:
  AckWindow(std::size_t window, WaitForAcks wait) : window_(window), wait_(wait) {}
  // False when the readers did not acknowledge within the wait's own timeout.
  bool after_write() {
    if (window_ == 0 || ++writes_ % window_ != 0) return true;
    return wait_();
  }

 private:
  std::size_t window_;
  WaitForAcks wait_;
  std::size_t writes_ = 0;
};

// The writer's line the scripts parse: first write to every sample acknowledged.
inline void print_written(std::size_t samples, std::size_t writes, double seconds,
                          bool acknowledged) {
  std::printf("wrote %zu samples in %zu writes, %s after %.3f s: %.0f samples/s\n", samples, writes,
              acknowledged ? "all acknowledged" : "NOT all acknowledged", seconds,
              seconds > 0 ? static_cast<double>(samples) / seconds : 0.0);
}

}  // namespace grindid::bench
