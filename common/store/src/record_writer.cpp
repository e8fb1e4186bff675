#include "grindid/store/record_writer.hpp"

#include <algorithm>
#include <exception>
#include <type_traits>

#include "grindid/store/utc_clock.hpp"

namespace grindid::store {

RecordWriter::RecordWriter(const std::string& store, const RunStart& run, WriterOptions options,
                           DuplicateSink on_duplicate, StorageFaultSink on_fault)
    : store_(open_store_writer(store)),
      options_(options),
      on_duplicate_(std::move(on_duplicate)),
      on_fault_(std::move(on_fault)),
      crashed_runs_closed_(store_->close_crashed_runs()),
      run_id_(store_->open_run(run)) {
  if (options_.batch_rows == 0) options_.batch_rows = 1;
  if (options_.max_backlog_rows < options_.batch_rows)
    options_.max_backlog_rows = options_.batch_rows;
  if (options_.retry_initial.count() <= 0) options_.retry_initial = std::chrono::milliseconds(1);
  options_.retry_max = std::max(options_.retry_max, options_.retry_initial);
}

RecordWriter::~RecordWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // Destructors must not throw; committed batches are already on disk.
  }
}

void RecordWriter::add(const SampleRow& row) {
  enqueue(row, "samples", counters_.samples_dropped);
}

void RecordWriter::add(const EstimateRow& row) {
  enqueue(row, "estimates", counters_.estimates_dropped);
}

void RecordWriter::add(const StatusRow& row) {
  StatusRow stamped = row;
  // Stamped on arrival, not when a retry finally commits it.
  if (stamped.received_utc.empty()) stamped.received_utc = utc_now_iso8601();
  enqueue(std::move(stamped), "status", counters_.status_dropped);
}

void RecordWriter::add(const TruthRow& row) {
  enqueue(row, "truth", counters_.truth_dropped);
}

void RecordWriter::add(const SourceStatusRow& row) {
  SourceStatusRow stamped = row;
  if (stamped.received_utc.empty()) stamped.received_utc = utc_now_iso8601();
  enqueue(std::move(stamped), "source_status", counters_.source_status_dropped);
}

void RecordWriter::add(const AdvisoryRow& row) {
  AdvisoryRow stamped = row;
  if (stamped.received_utc.empty()) stamped.received_utc = utc_now_iso8601();
  enqueue(std::move(stamped), "advisories", counters_.advisories_dropped);
}

void RecordWriter::add(const SkipRow& row) {
  enqueue(row, "estimate_skips", counters_.skips_dropped);
}

void RecordWriter::enqueue(Row row, const char* table, std::uint64_t& dropped) {
  if (closed_) throw StoreError(path() + ": write after the run was closed");
  if (pending_.size() >= options_.max_backlog_rows) {
    ++dropped;
    StorageFault fault;
    fault.kind = StorageFault::Kind::kRowDropped;
    fault.table = table;
    report(fault);
  } else {
    if (pending_.empty()) batch_started_ = std::chrono::steady_clock::now();
    pending_.push_back(std::move(row));
  }
  flush_if_due();
}

bool RecordWriter::flush_if_due() {
  if (pending_.empty()) return false;
  const auto now = std::chrono::steady_clock::now();
  if (failing_) {
    if (now < next_retry_) return false;
  } else {
    const bool full = pending_.size() >= options_.batch_rows;
    const bool old = now - batch_started_ >= options_.batch_interval;
    if (!full && !old) return false;
  }
  return write_pending();
}

bool RecordWriter::flush() {
  if (pending_.empty()) return true;
  return write_pending();
}

bool RecordWriter::write_pending() {
  // One transaction per batch_rows rows, so a backlog is committed in pieces a nearly full disk
  // can still take, and each piece leaves memory as soon as it is on disk.
  try {
    while (!pending_.empty()) write_batch(std::min(pending_.size(), options_.batch_rows));
  } catch (const StoreError& error) {
    if (!error.transient()) throw;
    on_write_failed(error);
    return false;
  }
  if (failing_) {
    failing_ = false;
    StorageFault fault;
    fault.kind = StorageFault::Kind::kRecovered;
    fault.outage = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now() - failing_since_);
    report(fault);
  }
  return true;
}

void RecordWriter::write_batch(std::size_t rows) {
  BatchTally tally;
  store_->write_batch(run_id_, pending_, rows, tally);
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(rows));
  if (!pending_.empty()) batch_started_ = std::chrono::steady_clock::now();
  ++counters_.transactions;
  const auto& c = tally.counted;
  counters_.samples_stored += c.samples_stored;
  counters_.estimates_stored += c.estimates_stored;
  counters_.status_stored += c.status_stored;
  counters_.truth_stored += c.truth_stored;
  counters_.source_status_stored += c.source_status_stored;
  counters_.advisories_stored += c.advisories_stored;
  counters_.skips_stored += c.skips_stored;
  counters_.sample_duplicates += c.sample_duplicates;
  counters_.estimate_duplicates += c.estimate_duplicates;
  counters_.truth_duplicates += c.truth_duplicates;
  counters_.advisory_duplicates += c.advisory_duplicates;
  counters_.skip_duplicates += c.skip_duplicates;
  if (on_duplicate_) {
    // Totals as they were when each duplicate was met, in order.
    std::uint64_t total = counters_.duplicates() - tally.duplicates.size();
    for (const auto& [table, key] : tally.duplicates) on_duplicate_(Duplicate{table, key, ++total});
  }
}

Database& RecordWriter::database() {
  if (Database* db = store_->sqlite_database()) return *db;
  throw StoreError(path() + ": not an SQLite database");
}

void RecordWriter::on_write_failed(const StoreError& error) {
  const auto now = std::chrono::steady_clock::now();
  if (!failing_) {
    failing_ = true;
    failing_since_ = now;
    retry_delay_ = options_.retry_initial;
  } else {
    retry_delay_ = std::min(retry_delay_ * 2, options_.retry_max);
  }
  next_retry_ = now + retry_delay_;
  ++counters_.failed_writes;
  StorageFault fault;
  fault.kind = StorageFault::Kind::kWriteFailed;
  fault.error = error.what();
  fault.retry_in = retry_delay_;
  report(fault);
}

void RecordWriter::report(StorageFault fault) const {
  if (!on_fault_) return;
  fault.backlog_rows = pending_.size();
  fault.failed_writes = counters_.failed_writes;
  fault.dropped_total = counters_.rows_dropped();
  on_fault_(fault);
}

void RecordWriter::close() {
  if (closed_) return;
  closed_ = true;
  if (!flush()) {
    // The disk is still full: what is left is lost, but counted and said so.
    for (const auto& row : pending_) {
      std::visit(
          [&](const auto& r) {
            using T = std::decay_t<decltype(r)>;
            if constexpr (std::is_same_v<T, SampleRow>) {
              ++counters_.samples_dropped;
            } else if constexpr (std::is_same_v<T, EstimateRow>) {
              ++counters_.estimates_dropped;
            } else if constexpr (std::is_same_v<T, StatusRow>) {
              ++counters_.status_dropped;
            } else if constexpr (std::is_same_v<T, TruthRow>) {
              ++counters_.truth_dropped;
            } else if constexpr (std::is_same_v<T, SourceStatusRow>) {
              ++counters_.source_status_dropped;
            } else if constexpr (std::is_same_v<T, AdvisoryRow>) {
              ++counters_.advisories_dropped;
            } else {
              static_assert(std::is_same_v<T, SkipRow>, "a row type without a counter");
              ++counters_.skips_dropped;
            }
          },
          row);
    }
    pending_.clear();
    StorageFault fault;
    fault.kind = StorageFault::Kind::kRowDropped;
    fault.error = "uncommitted at close";
    report(fault);
  }
  try {
    store_->close_run(run_id_, counters_);
  } catch (const StoreError& error) {
    if (!error.transient()) throw;
    // The run stays open in the file, as after a killed recorder; the rows committed are sound.
    StorageFault fault;
    fault.kind = StorageFault::Kind::kWriteFailed;
    fault.error = std::string("cannot close the run row: ") + error.what();
    report(fault);
  }
}

}  // namespace grindid::store
