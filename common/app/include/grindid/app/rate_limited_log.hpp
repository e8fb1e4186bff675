// Logging for events that can repeat thousands of times a second (bad datagrams, malformed
// lines, gaps): per kind of event, the first `burst` messages of each period are logged, the rest
// only counted, and the next logged message says how many were suppressed. Counting the events
// themselves is the caller's job (counters that reach the status topic); this only keeps the log
// readable.
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <string>

namespace grindid::app {

class RateLimitedLog {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RateLimitedLog(std::chrono::milliseconds period = std::chrono::seconds(1),
                          int burst = 3);

  // Logs message under kind (e.g. "malformed") unless kind's burst is used up in this period.
  // Returns whether it was logged.
  bool log(spdlog::level::level_enum level, const std::string& kind, const std::string& message,
           Clock::time_point now = Clock::now());
  bool warn(const std::string& kind, const std::string& message) {
    return log(spdlog::level::warn, kind, message);
  }

  // Messages of kind not logged since the last one that was.
  std::uint64_t suppressed(const std::string& kind) const;

 private:
  struct Kind {
    Clock::time_point period_start;
    int logged_in_period = 0;
    std::uint64_t suppressed = 0;
  };

  std::chrono::milliseconds period_;
  int burst_;
  std::map<std::string, Kind> kinds_;
};

}  // namespace grindid::app
