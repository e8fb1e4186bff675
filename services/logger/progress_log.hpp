// The periodic "rows stored, rate, duplicates" line of the logger.
#pragma once

#include <chrono>
#include <cstdint>

#include "grindid/store/record_writer.hpp"

namespace grindid::logger {

class ProgressLog {
 public:
  explicit ProgressLog(std::chrono::milliseconds interval);

  // Logs when the interval has passed since the last line.
  // Says so when writes failed or rows were dropped (backlog_rows: rows retained now), and how
  // many advisories were refused (advisory_filter.hpp) when any were.
  void maybe_log(const store::WriterCounters& counters, std::uint64_t lost,
                 std::size_t backlog_rows, std::uint64_t advisories_refused = 0);
  // Logs the totals now (at exit), with the storage faults if there were any.
  void log_final(const store::WriterCounters& counters, std::uint64_t lost,
                 std::uint64_t advisories_refused = 0);

 private:
  using Clock = std::chrono::steady_clock;
  std::chrono::milliseconds interval_;
  Clock::time_point started_ = Clock::now();
  Clock::time_point last_ = started_;
  std::uint64_t last_rows_ = 0;
};

}  // namespace grindid::logger
