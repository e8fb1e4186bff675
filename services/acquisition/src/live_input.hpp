// One live input of the acquisition (a Net F/T sensor, a CSV line stream): it reads what its
// descriptors have ready without blocking and turns it into InputRecords, counting whatever it
// refuses. LiveSource polls every input's descriptors and aligns their records (input_aligner).
#pragma once

#include <chrono>
#include <cmath>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "grindid/app/rate_limited_log.hpp"
#include "grindid/dds/conversions.hpp"

namespace grindid::acquisition {

using LiveClock = std::chrono::steady_clock;

inline constexpr double kUnknown = std::nan("");

// One reading of one input, in SI units; NaN for what the input does not measure.
struct InputRecord {
  double time_s = kUnknown;  // the input's own stream time
  double utc_s = kUnknown;   // absolute UTC seconds (sensor clock or arrival)
  LiveClock::time_point arrival;
  double force_n = kUnknown;
  double penetration_m = kUnknown;
  double velocity_mps = kUnknown;
  double power_w = kUnknown;
  std::optional<bool> in_contact;  // when the input decides contact itself
};

// How an input reacts to trouble; one policy for every input of a source.
struct InputPolicy {
  bool stop_on_bad_input = false;  // on_bad_input: stop (else skip)
  double silence_timeout_s = 1.0;  // no data for this long counts a silence
  bool stop_on_silence = false;    // on_silence: stop (else keep waiting)
  bool stop_on_disconnect = true;  // on_disconnect: stop (else accept the next peer)
};

class LiveInput {
 public:
  virtual ~LiveInput() = default;
  // "netft 192.168.1.1:49152", "stream stdin", ... for messages.
  virtual const std::string& name() const = 0;
  // Descriptors to poll for reading (may change, e.g. after a TCP peer connects).
  virtual std::vector<int> descriptors() const = 0;
  // Reads what fd has ready (non-blocking) and queues the records.
  virtual void on_readable(int fd, LiveClock::time_point now) = 0;
  // Called once when publishing begins (a sensor is asked to stream).
  virtual void start(LiveClock::time_point /*now*/) {}
  // Called at least every poll period: silence detection, periodic requests.
  virtual void on_tick(LiveClock::time_point now) = 0;
  // Next queued record in order.
  std::optional<InputRecord> pop() {
    if (queue_.empty()) return std::nullopt;
    InputRecord r = queue_.front();
    queue_.pop_front();
    return r;
  }
  // No more records will come (end of file, peer gone under on_disconnect: stop, bad input
  // under a stop policy). failure() says why when it is an error rather than a normal end.
  bool ended() const { return ended_; }
  const std::string& failure() const { return failure_; }
  const dds::SourceCounters& counters() const { return counters_; }

 protected:
  void push(const InputRecord& record) { queue_.push_back(record); }
  void end(std::string failure = {}) {
    ended_ = true;
    if (failure_.empty()) failure_ = std::move(failure);
  }

  dds::SourceCounters counters_;
  app::RateLimitedLog log_;

 private:
  std::deque<InputRecord> queue_;
  bool ended_ = false;
  std::string failure_;
};

// Wall-clock now as UTC seconds since 1970.
inline double utc_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace grindid::acquisition

namespace grindid::acquisition {

// Counts one silence per stretch of time without data longer than the timeout.
class SilenceWatch {
 public:
  explicit SilenceWatch(double timeout_s, LiveClock::time_point start)
      : timeout_(std::chrono::duration_cast<LiveClock::duration>(
            std::chrono::duration<double>(timeout_s))),
        last_(start) {}
  void data(LiveClock::time_point now) {
    last_ = now;
    silent_ = false;
  }
  // True once when a silence begins.
  bool check(LiveClock::time_point now) {
    if (silent_ || now - last_ < timeout_) return false;
    silent_ = true;
    return true;
  }
  bool silent() const { return silent_; }
  double silent_for_s(LiveClock::time_point now) const {
    return std::chrono::duration<double>(now - last_).count();
  }

 private:
  LiveClock::duration timeout_;
  LiveClock::time_point last_;
  bool silent_ = false;
};

}  // namespace grindid::acquisition
