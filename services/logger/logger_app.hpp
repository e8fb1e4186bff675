// grindid-logger: records every grindid topic into SQLite.
// Two threads: the DDS thread (run()) waits on a WaitSet, takes every sample, filters it and
// pushes the rows into a bounded queue (row_queue.hpp); the store thread pops them and hands them
// to the batched writer. The DDS side never waits on the disk: a reader history that the logger
// leaves filling costs Fast DDS time on every arriving fragment (a linear search of the
// history), which made the single-threaded logger fall further behind the more it lagged. When
// the queue is full the DDS thread stops taking, and the KEEP_ALL readers hold the rest (never a
// drop). stop() ends run() after the readers are drained, the queue is written and the run row
// is closed.
#pragma once

#include <atomic>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "advisory_filter.hpp"
#include "follower_watch.hpp"
#include "grindid/dds/batch_readers.hpp"
#include "grindid/dds/data_waiter.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/source_watchdog.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/store/record_writer.hpp"
#include "held_rows.hpp"
#include "logger_config.hpp"
#include "origin_filter.hpp"
#include "progress_log.hpp"
#include "row_queue.hpp"
#include "storage_alarm.hpp"

namespace grindid::app {
class StopSignal;
}

namespace grindid::logger {

class LoggerApp {
 public:
  // Opens the database (new run row) and creates the readers. Throws on any failure.
  LoggerApp(const LoggerConfig& config, int domain_id);
  ~LoggerApp();

  // Records until stop() or a stop signal; then drains, commits and closes the run. Returns 0.
  int run(const app::StopSignal* signal = nullptr);
  // Thread-safe: asks run() to finish.
  void stop();

  // After run() returned (the store thread owns the writer while it runs).
  const store::WriterCounters& counters() const { return writer_->counters(); }

 private:
  // DDS thread: takes from every reader into outbox_; returns how many samples it took.
  std::size_t take_all();
  // DDS thread: pushes outbox_ into the queue, with the counts the progress line shows.
  void send_rows();
  // Store thread: writes what the queue hands out until it is closed and empty, then commits
  // and closes the run.
  void store_rows();
  void drain();
  void on_duplicate(const store::Duplicate& duplicate);
  void commit_before_close();
  void on_source_status(const dds::SourceStatusMsg& status);
  // Logs and records the sources that fell silent, were lost or came back since the last check.
  void check_sources();
  // queue_overflows: as the source's status said (none in the watchdog's rows).
  void record_source_state(const std::string& source_id, std::uint64_t epoch,
                           const std::string& state, const char* origin,
                           std::optional<std::uint64_t> samples_published, double quiet_s,
                           std::optional<std::uint64_t> queue_overflows = std::nullopt);
  std::uint64_t lost() const;

  LoggerConfig config_;
  StorageAlarm storage_alarm_;  // before the writer, which reports to it until it is destroyed
  std::unique_ptr<store::RecordWriter> writer_;
  dds::Participant participant_;
  // Members die in reverse order: the waiter before the readers it watches, the readers
  // before the participant, and the writer (run row already closed by run()) last.
  std::unique_ptr<dds::ContactSampleReader> samples_;
  std::unique_ptr<dds::EstimateReader> estimates_;
  std::unique_ptr<dds::TypedReader<dds::EstimatorStatusMsg>> estimator_status_;
  std::unique_ptr<dds::TypedReader<dds::SourceStatusMsg>> source_status_;
  std::unique_ptr<dds::TypedReader<dds::SimTruthMsg>> truth_;
  // Null when the middleware refused the reader (DDS-Security permissions without the topic).
  std::unique_ptr<dds::TypedReader<dds::AdvisoryMsg>> advisories_;
  dds::DataWaiter waiter_;
  ProgressLog progress_;
  // Last received state per stream (source_id, epoch): a restarted source's new epoch is
  // recorded running although its previous epoch finished.
  std::map<std::pair<std::string, std::uint64_t>, int> source_states_;
  std::map<std::string, std::string> source_kinds_;  // as their status said
  // Per source, the epoch of its latest sample or status: the stream the watchdog's verdicts
  // (which are per source: is it sending at all) are recorded for.
  std::map<std::string, std::uint64_t> current_epochs_;
  dds::SourceWatchdog source_watchdog_;
  OriginFilter origin_filter_;
  AdvisoryFilter advisory_filter_;
  // Samples, estimates and skipped runs of a stream from a new participant while its owner is still
  // matched (held_rows.hpp): 3 s is the 1.5 s lease with room for a late announcement and a loaded
  // host; 65536 rows are 2 min of a 512 Hz stream.
  static constexpr std::size_t kHeldRows = 65536;
  static constexpr std::chrono::milliseconds kMaxHold{3000};
  HeldRows<dds::ContactSampleMsg> held_samples_{kHeldRows, kMaxHold};
  HeldRows<dds::EstimateMsg> held_estimates_{kHeldRows, kMaxHold};
  HeldRows<store::SkipRow> held_skips_{kHeldRows, kMaxHold};
  FollowerWatch follower_watch_;
  // Rows between the threads: 131072 rows are about 0.4 s of the store's work at 300 k rows/s,
  // enough to ride out a commit, small enough to be written within the drain at a stop.
  static constexpr std::size_t kQueuedRows = 131072;
  RowQueue queue_{kQueuedRows};
  RowQueue::Rows outbox_;  // DDS thread: rows taken, not yet pushed
  // Written by the DDS thread for the store thread's progress line.
  std::atomic<std::uint64_t> lost_seen_{0};
  std::atomic<std::uint64_t> advisories_refused_seen_{0};
  std::exception_ptr store_error_;  // set by the store thread when it died
  std::atomic<bool> stop_requested_{false};
};

}  // namespace grindid::logger
