// Rate-limited progress lines for long files: "37.5 % (12000 rows, 85000 rows/s)".
#pragma once

#include <chrono>
#include <cstdint>

namespace grindid::offline {

class ProgressReporter {
 public:
  explicit ProgressReporter(double interval_s);

  // Logs at info level when interval_s has passed since the last line.
  void update(std::uint64_t rows, std::uint64_t bytes_done, std::uint64_t bytes_total);
  // Logs the final totals.
  void finish(std::uint64_t rows);

 private:
  using Clock = std::chrono::steady_clock;
  std::chrono::duration<double> interval_;
  Clock::time_point started_;
  Clock::time_point last_;
};

}  // namespace grindid::offline
