#include "grindid/store/record_writer.hpp"

#include <algorithm>
#include <exception>
#include <type_traits>
#include <vector>

#include "grindid/store/schema.hpp"
#include "grindid/store/utc_clock.hpp"

namespace grindid::store {
namespace {

constexpr const char* kInsertSample =
    "INSERT OR IGNORE INTO samples(run_id, source_id, seq, stamp_s, penetration_m, velocity_mps, "
    "force_n, power_setpoint_w, in_contact, utc_s, epoch) "
    "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)";
constexpr const char* kInsertEstimate =
    "INSERT OR IGNORE INTO estimates(run_id, estimator_id, algorithm, source_id, seq, stamp_s, "
    "stiffness, damping, exponent, stiffness_sd, damping_sd, exponent_sd, predicted_force_n, "
    "innovation_n, nis, flags, update_ns, epoch) "
    "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18)";
constexpr const char* kInsertStatus =
    "INSERT INTO status(run_id, received_utc, estimator_id, algorithm, updates, skipped, "
    "rejected, repaired, samples_received, config_summary, finished, reopened) "
    "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)";
constexpr const char* kInsertTruth =
    "INSERT OR IGNORE INTO truth(run_id, source_id, seq_begin, stamp_s, power_setpoint_w, "
    "stiffness, damping, exponent, epoch) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)";

constexpr const char* kInsertSourceStatus =
    "INSERT INTO source_status(run_id, received_utc, source_id, source_kind, state, origin, "
    "samples_published, quiet_s, epoch, queue_overflows) "
    "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)";

std::int64_t as_int(std::uint64_t value) {
  return static_cast<std::int64_t>(value);
}

Database open_with_schema(const std::string& path) {
  Database db(path, Database::Mode::kReadWriteCreate);
  create_schema(db);
  return db;
}

// A run still open in the file lost its recorder (killed, or the machine went down): mark it
// crashed, with the rows it had committed, before this recorder's run begins. ended_utc stays
// NULL: when it died is unknown. (One recorder per file: a second live one would be misjudged.)
std::int64_t close_crashed_runs(Database& db) {
  auto close = db.prepare(
      "UPDATE runs SET end_state = ?1, "
      "samples_stored = (SELECT COUNT(*) FROM samples s WHERE s.run_id = runs.run_id), "
      "estimates_stored = (SELECT COUNT(*) FROM estimates e WHERE e.run_id = runs.run_id) "
      "WHERE ended_utc IS NULL AND end_state IS NULL");
  close.bind(1, std::string(kRunCrashed));
  close.step();
  return db.changes();
}

std::int64_t open_run(Database& db, const RunStart& run) {
  auto insert = db.prepare(
      "INSERT INTO runs(started_utc, domain_id, host, logger_config) VALUES(?1, ?2, ?3, ?4)");
  insert.bind(1, utc_now_iso8601());
  if (run.domain_id) {
    insert.bind(2, static_cast<std::int64_t>(*run.domain_id));
  } else {
    insert.bind_null(2);
  }
  insert.bind(3, run.host.empty() ? host_name() : run.host);
  insert.bind(4, run.logger_config);
  insert.step();
  return db.last_insert_rowid();
}

}  // namespace

// What one batch did, applied to the counters only once its transaction has committed (a rolled
// back batch is written again later and must not be counted twice).
struct RecordWriter::BatchTally {
  WriterCounters counted;
  std::vector<std::pair<const char*, std::string>> duplicates;  // table, key
};

RecordWriter::RecordWriter(const std::string& path, const RunStart& run, WriterOptions options,
                           DuplicateSink on_duplicate, StorageFaultSink on_fault)
    : db_(open_with_schema(path)),
      options_(options),
      on_duplicate_(std::move(on_duplicate)),
      on_fault_(std::move(on_fault)),
      insert_sample_(db_, kInsertSample),
      insert_estimate_(db_, kInsertEstimate),
      insert_status_(db_, kInsertStatus),
      insert_truth_(db_, kInsertTruth),
      crashed_runs_closed_(close_crashed_runs(db_)),
      insert_source_status_(db_, kInsertSourceStatus),
      run_id_(open_run(db_, run)) {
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

void RecordWriter::enqueue(Row row, const char* table, std::uint64_t& dropped) {
  if (closed_) throw StoreError(db_.path() + ": write after the run was closed");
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
    abandon_transaction();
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
  db_.exec("BEGIN");
  for (std::size_t i = 0; i < rows; ++i) {
    std::visit([&](const auto& row) { insert(row, tally); }, pending_[i]);
  }
  db_.exec("COMMIT");
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(rows));
  if (!pending_.empty()) batch_started_ = std::chrono::steady_clock::now();
  ++counters_.transactions;
  const auto& c = tally.counted;
  counters_.samples_stored += c.samples_stored;
  counters_.estimates_stored += c.estimates_stored;
  counters_.status_stored += c.status_stored;
  counters_.truth_stored += c.truth_stored;
  counters_.source_status_stored += c.source_status_stored;
  counters_.sample_duplicates += c.sample_duplicates;
  counters_.estimate_duplicates += c.estimate_duplicates;
  counters_.truth_duplicates += c.truth_duplicates;
  if (on_duplicate_) {
    // Totals as they were when each duplicate was met, in order.
    std::uint64_t total = counters_.duplicates() - tally.duplicates.size();
    for (const auto& [table, key] : tally.duplicates) on_duplicate_(Duplicate{table, key, ++total});
  }
}

bool RecordWriter::insert(const SampleRow& row, BatchTally& tally) {
  auto& s = insert_sample_;
  s.bind(1, run_id_).bind(2, row.source_id).bind(3, as_int(row.seq)).bind(4, row.stamp_s);
  s.bind(5, row.penetration_m).bind(6, row.velocity_mps).bind(7, row.force_n);
  s.bind(8, row.power_setpoint_w).bind(9, std::int64_t{row.in_contact ? 1 : 0});
  s.bind(10, row.utc_s).bind(11, as_int(row.epoch));
  s.step();
  s.reset();
  if (db_.changes() > 0) {
    ++tally.counted.samples_stored;
    return true;
  }
  ++tally.counted.sample_duplicates;
  tally.duplicates.emplace_back("samples", "source_id=" + row.source_id +
                                               " epoch=" + std::to_string(row.epoch) +
                                               " seq=" + std::to_string(row.seq));
  return false;
}

bool RecordWriter::insert(const EstimateRow& row, BatchTally& tally) {
  auto& s = insert_estimate_;
  s.bind(1, run_id_).bind(2, row.estimator_id).bind(3, row.algorithm).bind(4, row.source_id);
  s.bind(5, as_int(row.seq)).bind(6, row.stamp_s).bind(7, row.stiffness).bind(8, row.damping);
  s.bind(9, row.exponent).bind(10, row.stiffness_sd).bind(11, row.damping_sd);
  s.bind(12, row.exponent_sd).bind(13, row.predicted_force_n).bind(14, row.innovation_n);
  s.bind(15, row.nis).bind(16, std::int64_t{row.flags}).bind(17, std::int64_t{row.update_ns});
  s.bind(18, as_int(row.epoch));
  s.step();
  s.reset();
  if (db_.changes() > 0) {
    ++tally.counted.estimates_stored;
    return true;
  }
  ++tally.counted.estimate_duplicates;
  tally.duplicates.emplace_back(
      "estimates", "estimator_id=" + row.estimator_id + " source_id=" + row.source_id +
                       " epoch=" + std::to_string(row.epoch) + " seq=" + std::to_string(row.seq));
  return false;
}

bool RecordWriter::insert(const StatusRow& row, BatchTally& tally) {
  auto& s = insert_status_;
  s.bind(1, run_id_).bind(2, row.received_utc);
  s.bind(3, row.estimator_id).bind(4, row.algorithm).bind(5, as_int(row.updates));
  s.bind(6, as_int(row.skipped)).bind(7, as_int(row.rejected)).bind(8, as_int(row.repaired));
  s.bind(9, as_int(row.samples_received)).bind(10, row.config_summary);
  s.bind(11, std::int64_t{row.finished ? 1 : 0});
  if (row.reopened) {
    s.bind(12, as_int(*row.reopened));
  } else {
    s.bind_null(12);
  }
  s.step();
  s.reset();
  ++tally.counted.status_stored;
  return true;
}

bool RecordWriter::insert(const TruthRow& row, BatchTally& tally) {
  auto& s = insert_truth_;
  s.bind(1, run_id_).bind(2, row.source_id).bind(3, as_int(row.seq_begin)).bind(4, row.stamp_s);
  s.bind(5, row.power_setpoint_w).bind(6, row.stiffness).bind(7, row.damping);
  s.bind(8, row.exponent).bind(9, as_int(row.epoch));
  s.step();
  s.reset();
  if (db_.changes() > 0) {
    ++tally.counted.truth_stored;
    return true;
  }
  ++tally.counted.truth_duplicates;
  tally.duplicates.emplace_back("truth", "source_id=" + row.source_id +
                                             " epoch=" + std::to_string(row.epoch) +
                                             " seq_begin=" + std::to_string(row.seq_begin));
  return false;
}

bool RecordWriter::insert(const SourceStatusRow& row, BatchTally& tally) {
  auto& s = insert_source_status_;
  s.bind(1, run_id_).bind(2, row.received_utc).bind(3, row.source_id).bind(4, row.source_kind);
  s.bind(5, row.state).bind(6, row.origin);
  if (row.samples_published) {
    s.bind(7, as_int(*row.samples_published));
  } else {
    s.bind_null(7);
  }
  s.bind(8, row.quiet_s).bind(9, as_int(row.epoch));
  if (row.queue_overflows) {
    s.bind(10, as_int(*row.queue_overflows));
  } else {
    s.bind_null(10);
  }
  s.step();
  s.reset();
  ++tally.counted.source_status_stored;
  return true;
}

void RecordWriter::abandon_transaction() {
  // A statement that failed mid-step keeps its error until reset.
  insert_sample_.reset();
  insert_estimate_.reset();
  insert_status_.reset();
  insert_truth_.reset();
  insert_source_status_.reset();
  // SQLite rolls some failed transactions back by itself (a full disk may); roll back the rest.
  if (db_.in_transaction()) {
    try {
      db_.exec("ROLLBACK");
    } catch (const StoreError&) {
      // Nothing more to undo: the next BEGIN starts afresh either way.
    }
  }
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
            } else {
              ++counters_.source_status_dropped;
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
    auto update = db_.prepare(
        "UPDATE runs SET ended_utc = ?1, samples_stored = ?2, estimates_stored = ?3, "
        "duplicates_ignored = ?4, end_state = ?5 WHERE run_id = ?6");
    update.bind(1, utc_now_iso8601()).bind(2, as_int(counters_.samples_stored));
    update.bind(3, as_int(counters_.estimates_stored)).bind(4, as_int(counters_.duplicates()));
    update.bind(5, std::string(kRunStopped)).bind(6, run_id_);
    update.step();
    // Fold the WAL back into the main file so a closed database is a single self-contained file.
    db_.exec("PRAGMA wal_checkpoint(TRUNCATE)");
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
