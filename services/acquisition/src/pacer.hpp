// Releases samples at their recorded times: real time (speed 1), faster or slower (speed x), or
// as fast as the readers take them (speed 0: reliable KEEP_ALL back-pressure paces the writer).
#pragma once

#include <chrono>
#include <functional>
#include <optional>

namespace grindid::acquisition {

class Pacer {
 public:
  // stop_requested is polled while waiting, so a stop never waits for a slow replay.
  Pacer(double speed, std::function<bool()> stop_requested);

  // Waits until the sample stamped time_s is due; false when a stop was requested meanwhile.
  bool wait_until_due(double time_s);

 private:
  double speed_;
  std::function<bool()> stop_requested_;
  std::optional<double> first_time_s_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace grindid::acquisition
