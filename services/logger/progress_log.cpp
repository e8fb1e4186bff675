#include "progress_log.hpp"

#include <spdlog/spdlog.h>

namespace grindid::logger {

ProgressLog::ProgressLog(std::chrono::milliseconds interval) : interval_(interval) {}

void ProgressLog::maybe_log(const store::WriterCounters& counters, std::uint64_t lost) {
  const auto now = Clock::now();
  if (now - last_ < interval_) return;
  const double seconds = std::chrono::duration<double>(now - last_).count();
  const auto rows = counters.rows_stored();
  spdlog::info(
      "stored {} rows ({} samples, {} estimates, {} status, {} truth), {:.0f} rows/s, "
      "{} duplicates ignored{}",
      rows, counters.samples_stored, counters.estimates_stored, counters.status_stored,
      counters.truth_stored, static_cast<double>(rows - last_rows_) / seconds,
      counters.duplicates(), lost ? fmt::format(", {} LOST by the middleware", lost) : "");
  last_ = now;
  last_rows_ = rows;
}

void ProgressLog::log_final(const store::WriterCounters& counters, std::uint64_t lost) {
  const double seconds = std::chrono::duration<double>(Clock::now() - started_).count();
  spdlog::info(
      "final: stored {} rows ({} samples, {} estimates, {} status, {} truth) in {:.1f} s, "
      "{} duplicates ignored ({} samples, {} estimates, {} truth), {} transactions, {} lost",
      counters.rows_stored(), counters.samples_stored, counters.estimates_stored,
      counters.status_stored, counters.truth_stored, seconds, counters.duplicates(),
      counters.sample_duplicates, counters.estimate_duplicates, counters.truth_duplicates,
      counters.transactions, lost);
}

}  // namespace grindid::logger
