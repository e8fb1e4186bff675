#include "progress_reporter.hpp"

#include <spdlog/spdlog.h>

namespace grindid::offline {

ProgressReporter::ProgressReporter(double interval_s)
    : interval_(interval_s), started_(Clock::now()), last_(started_) {}

void ProgressReporter::update(std::uint64_t rows, std::uint64_t bytes_done,
                              std::uint64_t bytes_total) {
  const auto now = Clock::now();
  if (now - last_ < interval_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  const double percent = bytes_total > 0 ? 100.0 * bytes_done / bytes_total : 0.0;
  spdlog::info("progress: {:.1f} % ({} rows, {:.0f} rows/s)", percent, rows, rows / elapsed);
}

void ProgressReporter::finish(std::uint64_t rows) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
  spdlog::info("processed {} rows in {:.2f} s ({:.0f} rows/s)", rows, elapsed,
               elapsed > 0.0 ? rows / elapsed : 0.0);
}

}  // namespace grindid::offline
