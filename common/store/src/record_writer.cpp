#include "grindid/store/record_writer.hpp"

#include <exception>

#include "grindid/store/schema.hpp"
#include "grindid/store/utc_clock.hpp"

namespace grindid::store {
namespace {

constexpr const char* kInsertSample =
    "INSERT OR IGNORE INTO samples(run_id, source_id, seq, stamp_s, penetration_m, velocity_mps, "
    "force_n, power_setpoint_w, in_contact, utc_s) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)";
constexpr const char* kInsertEstimate =
    "INSERT OR IGNORE INTO estimates(run_id, estimator_id, algorithm, source_id, seq, stamp_s, "
    "stiffness, damping, exponent, stiffness_sd, damping_sd, exponent_sd, predicted_force_n, "
    "innovation_n, nis, flags, update_ns) "
    "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17)";
constexpr const char* kInsertStatus =
    "INSERT INTO status(run_id, received_utc, estimator_id, algorithm, updates, skipped, "
    "rejected, repaired, samples_received, config_summary, finished, reopened) "
    "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)";
constexpr const char* kInsertTruth =
    "INSERT OR IGNORE INTO truth(run_id, source_id, seq_begin, stamp_s, power_setpoint_w, "
    "stiffness, damping, exponent) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)";

std::int64_t as_int(std::uint64_t value) {
  return static_cast<std::int64_t>(value);
}

Database open_with_schema(const std::string& path) {
  Database db(path, Database::Mode::kReadWriteCreate);
  create_schema(db);
  return db;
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

RecordWriter::RecordWriter(const std::string& path, const RunStart& run, WriterOptions options,
                           DuplicateSink on_duplicate)
    : db_(open_with_schema(path)),
      options_(options),
      on_duplicate_(std::move(on_duplicate)),
      insert_sample_(db_, kInsertSample),
      insert_estimate_(db_, kInsertEstimate),
      insert_status_(db_, kInsertStatus),
      insert_truth_(db_, kInsertTruth),
      run_id_(open_run(db_, run)) {
  if (options_.batch_rows == 0) options_.batch_rows = 1;
}

RecordWriter::~RecordWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // Destructors must not throw; committed batches are already on disk.
  }
}

void RecordWriter::add(const SampleRow& row) {
  before_insert();
  auto& s = insert_sample_;
  s.bind(1, run_id_).bind(2, row.source_id).bind(3, as_int(row.seq)).bind(4, row.stamp_s);
  s.bind(5, row.penetration_m).bind(6, row.velocity_mps).bind(7, row.force_n);
  s.bind(8, row.power_setpoint_w).bind(9, std::int64_t{row.in_contact ? 1 : 0});
  s.bind(10, row.utc_s);
  s.step();
  s.reset();
  after_insert(db_.changes() > 0, "samples",
               "source_id=" + row.source_id + " seq=" + std::to_string(row.seq),
               counters_.samples_stored, counters_.sample_duplicates);
}

void RecordWriter::add(const EstimateRow& row) {
  before_insert();
  auto& s = insert_estimate_;
  s.bind(1, run_id_).bind(2, row.estimator_id).bind(3, row.algorithm).bind(4, row.source_id);
  s.bind(5, as_int(row.seq)).bind(6, row.stamp_s).bind(7, row.stiffness).bind(8, row.damping);
  s.bind(9, row.exponent).bind(10, row.stiffness_sd).bind(11, row.damping_sd);
  s.bind(12, row.exponent_sd).bind(13, row.predicted_force_n).bind(14, row.innovation_n);
  s.bind(15, row.nis).bind(16, std::int64_t{row.flags}).bind(17, std::int64_t{row.update_ns});
  s.step();
  s.reset();
  after_insert(db_.changes() > 0, "estimates",
               "estimator_id=" + row.estimator_id + " source_id=" + row.source_id +
                   " seq=" + std::to_string(row.seq),
               counters_.estimates_stored, counters_.estimate_duplicates);
}

void RecordWriter::add(const StatusRow& row) {
  before_insert();
  auto& s = insert_status_;
  s.bind(1, run_id_).bind(2, row.received_utc.empty() ? utc_now_iso8601() : row.received_utc);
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
  ++counters_.status_stored;
  ++pending_;
  flush_if_due();
}

void RecordWriter::add(const TruthRow& row) {
  before_insert();
  auto& s = insert_truth_;
  s.bind(1, run_id_).bind(2, row.source_id).bind(3, as_int(row.seq_begin)).bind(4, row.stamp_s);
  s.bind(5, row.power_setpoint_w).bind(6, row.stiffness).bind(7, row.damping);
  s.bind(8, row.exponent);
  s.step();
  s.reset();
  after_insert(db_.changes() > 0, "truth",
               "source_id=" + row.source_id + " seq_begin=" + std::to_string(row.seq_begin),
               counters_.truth_stored, counters_.truth_duplicates);
}

void RecordWriter::before_insert() {
  if (closed_) throw StoreError(db_.path() + ": write after the run was closed");
  if (!in_transaction_) {
    db_.exec("BEGIN");
    in_transaction_ = true;
    batch_started_ = std::chrono::steady_clock::now();
  }
}

void RecordWriter::after_insert(bool inserted, const char* table, const std::string& key,
                                std::uint64_t& stored, std::uint64_t& duplicates) {
  ++pending_;
  if (inserted) {
    ++stored;
  } else {
    ++duplicates;
    if (on_duplicate_) on_duplicate_(Duplicate{table, key, counters_.duplicates()});
  }
  flush_if_due();
}

bool RecordWriter::flush_if_due() {
  if (!in_transaction_) return false;
  const bool full = pending_ >= options_.batch_rows;
  const bool old = std::chrono::steady_clock::now() - batch_started_ >= options_.batch_interval;
  if (!full && !old) return false;
  commit();
  return true;
}

void RecordWriter::flush() {
  if (in_transaction_) commit();
}

void RecordWriter::commit() {
  db_.exec("COMMIT");
  in_transaction_ = false;
  pending_ = 0;
  ++counters_.transactions;
}

void RecordWriter::close() {
  if (closed_) return;
  flush();
  auto update = db_.prepare(
      "UPDATE runs SET ended_utc = ?1, samples_stored = ?2, estimates_stored = ?3, "
      "duplicates_ignored = ?4 WHERE run_id = ?5");
  update.bind(1, utc_now_iso8601()).bind(2, as_int(counters_.samples_stored));
  update.bind(3, as_int(counters_.estimates_stored)).bind(4, as_int(counters_.duplicates()));
  update.bind(5, run_id_);
  update.step();
  closed_ = true;
  // Fold the WAL back into the main file so a closed database is a single self-contained file.
  db_.exec("PRAGMA wal_checkpoint(TRUNCATE)");
}

}  // namespace grindid::store
