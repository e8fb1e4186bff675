// The estimator's view of whether its source is still there: logs (once per change) when the
// followed source falls silent, is lost or comes back, and tells when an estimator that exits
// when finished should give up on a source that vanished without FINISHED.
#pragma once

#include <chrono>
#include <string>

#include "grindid/dds/source_watchdog.hpp"

namespace grindid::estimator {

// Exit code of an estimator with --exit-when-finished whose source vanished without FINISHED:
// it ended cleanly (estimates acknowledged, final status sent) but the stream is incomplete.
inline constexpr int kExitSourceLost = 3;

class SourceLossWatch {
 public:
  using Clock = dds::SourceWatchdog::Clock;

  // grace: how long the followed source may send nothing (no sample, no status) before
  // gave_up() says so; never less than the watchdog's lost time.
  SourceLossWatch(std::string estimator_id, std::chrono::milliseconds grace,
                  dds::SourceWatchdogSettings settings = {});

  void on_sample(const std::string& source_id, Clock::time_point now);
  void on_status(const std::string& source_id, bool finished, std::uint64_t samples_published,
                 Clock::time_point now);
  // Logs the followed source's changes since the last call (other sources are the tracker's
  // business). An empty followed id (no sample yet) logs nothing.
  void check(const std::string& followed, Clock::time_point now);
  // The followed source is lost, has sent nothing for the grace, and its participant is gone
  // (writer_matched false: no samples writer is matched any more, which the participant lease
  // decides within 2 s of a death). A source whose writer is still matched is stalled, not gone
  // (a writer busy sending its history to a restarted reader stalled the stream for 5 s), and
  // is waited for.
  bool gave_up(const std::string& followed, bool writer_matched, Clock::time_point now) const;

  std::chrono::milliseconds grace() const { return grace_; }

 private:
  std::string estimator_id_;
  std::chrono::milliseconds grace_;
  dds::SourceWatchdog watchdog_;
};

}  // namespace grindid::estimator
