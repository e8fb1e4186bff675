#include "progress_log.hpp"

#include <spdlog/spdlog.h>

#include <string>

namespace grindid::logger {

ProgressLog::ProgressLog(std::chrono::milliseconds interval) : interval_(interval) {}

namespace {

// Empty while the store is healthy and nothing was ever dropped.
std::string storage_state(const store::WriterCounters& counters, std::size_t backlog_rows) {
  if (counters.failed_writes == 0 && counters.rows_dropped() == 0) return "";
  return fmt::format(
      ", {} failed writes, {} rows retained, {} DROPPED ({} samples, {} estimates, "
      "{} status, {} truth, {} source status, {} skipped runs, {} advisories)",
      counters.failed_writes, backlog_rows, counters.rows_dropped(), counters.samples_dropped,
      counters.estimates_dropped, counters.status_dropped, counters.truth_dropped,
      counters.source_status_dropped, counters.skips_dropped, counters.advisories_dropped);
}

// Empty while no advisory was refused (advisory_filter.hpp).
std::string refused_text(std::uint64_t advisories_refused) {
  if (advisories_refused == 0) return "";
  return fmt::format(", {} advisories refused", advisories_refused);
}

}  // namespace

void ProgressLog::maybe_log(const store::WriterCounters& counters, std::uint64_t lost,
                            std::size_t backlog_rows, std::uint64_t advisories_refused) {
  const auto now = Clock::now();
  if (now - last_ < interval_) return;
  const double seconds = std::chrono::duration<double>(now - last_).count();
  const auto rows = counters.rows_stored();
  spdlog::info(
      "stored {} rows ({} samples, {} estimates, {} status, {} truth, {} source status, "
      "{} skipped runs, {} advisories), {:.0f} rows/s, {} duplicates ignored{}{}{}",
      rows, counters.samples_stored, counters.estimates_stored, counters.status_stored,
      counters.truth_stored, counters.source_status_stored, counters.skips_stored,
      counters.advisories_stored, static_cast<double>(rows - last_rows_) / seconds,
      counters.duplicates(), refused_text(advisories_refused),
      lost ? fmt::format(", {} LOST by the middleware", lost) : "",
      storage_state(counters, backlog_rows));
  last_ = now;
  last_rows_ = rows;
}

void ProgressLog::log_final(const store::WriterCounters& counters, std::uint64_t lost,
                            std::uint64_t advisories_refused) {
  const double seconds = std::chrono::duration<double>(Clock::now() - started_).count();
  spdlog::info(
      "final: stored {} rows ({} samples, {} estimates, {} status, {} truth, {} source status, "
      "{} skipped runs, {} advisories) in {:.1f} s, {} duplicates ignored ({} samples, "
      "{} estimates, {} truth, {} skipped runs, {} advisories){}, {} transactions, {} lost",
      counters.rows_stored(), counters.samples_stored, counters.estimates_stored,
      counters.status_stored, counters.truth_stored, counters.source_status_stored,
      counters.skips_stored, counters.advisories_stored, seconds, counters.duplicates(),
      counters.sample_duplicates, counters.estimate_duplicates, counters.truth_duplicates,
      counters.skip_duplicates, counters.advisory_duplicates, refused_text(advisories_refused),
      counters.transactions, lost);
  if (const auto storage = storage_state(counters, 0); !storage.empty()) {
    spdlog::error("final: storage faults{}", storage);
  }
}

}  // namespace grindid::logger
