#include "sqlite_writer.hpp"

#include "grindid/store/schema.hpp"
#include "grindid/store/utc_clock.hpp"
#include "row_mapping.hpp"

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

std::string insert_advisory_sql() {
  return std::string("INSERT OR IGNORE INTO advisories(") + mapping::kAdvisoryColumns +
         ") VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)";
}

std::string insert_skip_sql() {
  return std::string("INSERT OR IGNORE INTO estimate_skips(") + mapping::kSkipColumns +
         ") VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)";
}

std::int64_t as_int(std::uint64_t value) {
  return static_cast<std::int64_t>(value);
}

Database open_with_schema(const std::string& path) {
  Database db(path, Database::Mode::kReadWriteCreate);
  create_schema(db);
  return db;
}

void bind_optional(Statement& s, int index, const std::optional<std::uint64_t>& value) {
  if (value) {
    s.bind(index, as_int(*value));
  } else {
    s.bind_null(index);
  }
}

}  // namespace

SqliteStoreWriter::SqliteStoreWriter(const std::string& path)
    : db_(open_with_schema(path)),
      insert_sample_(db_, kInsertSample),
      insert_estimate_(db_, kInsertEstimate),
      insert_status_(db_, kInsertStatus),
      insert_truth_(db_, kInsertTruth),
      insert_source_status_(db_, kInsertSourceStatus),
      insert_advisory_(db_, insert_advisory_sql()),
      insert_skip_(db_, insert_skip_sql()) {}

// A run still open in the file lost its recorder (killed, or the machine went down): mark it
// crashed, with the rows it had committed, before this recorder's run begins. ended_utc stays
// NULL: when it died is unknown. (One recorder per file: a second live one would be misjudged.)
std::int64_t SqliteStoreWriter::close_crashed_runs() {
  auto close = db_.prepare(
      "UPDATE runs SET end_state = ?1, "
      "samples_stored = (SELECT COUNT(*) FROM samples s WHERE s.run_id = runs.run_id), "
      "estimates_stored = (SELECT COUNT(*) FROM estimates e WHERE e.run_id = runs.run_id), "
      "advisories_stored = (SELECT COUNT(*) FROM advisories a WHERE a.run_id = runs.run_id), "
      "skips_stored = (SELECT COUNT(*) FROM estimate_skips k WHERE k.run_id = runs.run_id) "
      "WHERE ended_utc IS NULL AND end_state IS NULL");
  close.bind(1, std::string(kRunCrashed));
  close.step();
  return db_.changes();
}

std::int64_t SqliteStoreWriter::open_run(const RunStart& run) {
  auto insert = db_.prepare(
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
  return db_.last_insert_rowid();
}

void SqliteStoreWriter::write_batch(std::int64_t run_id, const std::deque<StoredRow>& rows,
                                    std::size_t count, BatchTally& tally) {
  try {
    db_.exec("BEGIN");
    for (std::size_t i = 0; i < count; ++i) {
      std::visit([&](const auto& row) { tally.count(row, insert(run_id, row)); }, rows[i]);
    }
    db_.exec("COMMIT");
  } catch (const StoreError&) {
    abandon_transaction();
    throw;
  }
}

bool SqliteStoreWriter::insert(std::int64_t run_id, const SampleRow& row) {
  auto& s = insert_sample_;
  // Unowned binds: the row lives in the writer's pending rows until after the reset below.
  s.bind(1, run_id).bind_unowned(2, row.source_id).bind(3, as_int(row.seq)).bind(4, row.stamp_s);
  s.bind(5, row.penetration_m).bind(6, row.velocity_mps).bind(7, row.force_n);
  s.bind(8, row.power_setpoint_w).bind(9, std::int64_t{row.in_contact ? 1 : 0});
  s.bind(10, row.utc_s).bind(11, as_int(row.epoch));
  s.step();
  s.reset();
  return db_.changes() > 0;
}

bool SqliteStoreWriter::insert(std::int64_t run_id, const EstimateRow& row) {
  auto& s = insert_estimate_;
  s.bind(1, run_id).bind_unowned(2, row.estimator_id).bind_unowned(3, row.algorithm);
  s.bind_unowned(4, row.source_id);
  s.bind(5, as_int(row.seq)).bind(6, row.stamp_s).bind(7, row.stiffness).bind(8, row.damping);
  s.bind(9, row.exponent).bind(10, row.stiffness_sd).bind(11, row.damping_sd);
  s.bind(12, row.exponent_sd).bind(13, row.predicted_force_n).bind(14, row.innovation_n);
  s.bind(15, row.nis).bind(16, std::int64_t{row.flags}).bind(17, std::int64_t{row.update_ns});
  s.bind(18, as_int(row.epoch));
  s.step();
  s.reset();
  return db_.changes() > 0;
}

bool SqliteStoreWriter::insert(std::int64_t run_id, const StatusRow& row) {
  auto& s = insert_status_;
  s.bind(1, run_id).bind(2, row.received_utc);
  s.bind(3, row.estimator_id).bind(4, row.algorithm).bind(5, as_int(row.updates));
  s.bind(6, as_int(row.skipped)).bind(7, as_int(row.rejected)).bind(8, as_int(row.repaired));
  s.bind(9, as_int(row.samples_received)).bind(10, row.config_summary);
  s.bind(11, std::int64_t{row.finished ? 1 : 0});
  bind_optional(s, 12, row.reopened);
  s.step();
  s.reset();
  return true;
}

bool SqliteStoreWriter::insert(std::int64_t run_id, const TruthRow& row) {
  auto& s = insert_truth_;
  s.bind(1, run_id).bind(2, row.source_id).bind(3, as_int(row.seq_begin)).bind(4, row.stamp_s);
  s.bind(5, row.power_setpoint_w).bind(6, row.stiffness).bind(7, row.damping);
  s.bind(8, row.exponent).bind(9, as_int(row.epoch));
  s.step();
  s.reset();
  return db_.changes() > 0;
}

bool SqliteStoreWriter::insert(std::int64_t run_id, const SourceStatusRow& row) {
  auto& s = insert_source_status_;
  s.bind(1, run_id).bind(2, row.received_utc).bind(3, row.source_id).bind(4, row.source_kind);
  s.bind(5, row.state).bind(6, row.origin);
  bind_optional(s, 7, row.samples_published);
  s.bind(8, row.quiet_s).bind(9, as_int(row.epoch));
  bind_optional(s, 10, row.queue_overflows);
  s.step();
  s.reset();
  return true;
}

// In mapping::kAdvisoryColumns order.
bool SqliteStoreWriter::insert(std::int64_t run_id, const AdvisoryRow& row) {
  auto& s = insert_advisory_;
  s.bind(1, run_id).bind(2, row.received_utc).bind(3, row.source_id).bind(4, as_int(row.epoch));
  s.bind(5, row.estimator_id).bind(6, row.stamp_s).bind(7, row.severity).bind(8, row.code);
  s.bind(9, row.message).bind(10, row.value).bind(11, row.reference).bind(12, row.limit);
  s.step();
  s.reset();
  return db_.changes() > 0;
}

// In mapping::kSkipColumns order.
bool SqliteStoreWriter::insert(std::int64_t run_id, const SkipRow& row) {
  auto& s = insert_skip_;
  s.bind(1, run_id).bind_unowned(2, row.estimator_id).bind_unowned(3, row.algorithm);
  s.bind_unowned(4, row.source_id).bind(5, as_int(row.epoch)).bind(6, as_int(row.first_seq));
  s.bind(7, as_int(row.count)).bind(8, std::int64_t{row.flags});
  s.step();
  s.reset();
  return db_.changes() > 0;
}

void SqliteStoreWriter::abandon_transaction() {
  // A statement that failed mid-step keeps its error until reset.
  insert_sample_.reset();
  insert_estimate_.reset();
  insert_status_.reset();
  insert_truth_.reset();
  insert_source_status_.reset();
  insert_advisory_.reset();
  insert_skip_.reset();
  // SQLite rolls some failed transactions back by itself (a full disk may); roll back the rest.
  if (db_.in_transaction()) {
    try {
      db_.exec("ROLLBACK");
    } catch (const StoreError&) {
      // Nothing more to undo: the next BEGIN starts afresh either way.
    }
  }
}

void SqliteStoreWriter::close_run(std::int64_t run_id, const WriterCounters& counters) {
  auto update = db_.prepare(
      "UPDATE runs SET ended_utc = ?1, samples_stored = ?2, estimates_stored = ?3, "
      "duplicates_ignored = ?4, end_state = ?5, advisories_stored = ?7, skips_stored = ?8 "
      "WHERE run_id = ?6");
  update.bind(1, utc_now_iso8601()).bind(2, as_int(counters.samples_stored));
  update.bind(3, as_int(counters.estimates_stored)).bind(4, as_int(counters.duplicates()));
  update.bind(5, std::string(kRunStopped)).bind(6, run_id);
  update.bind(7, as_int(counters.advisories_stored)).bind(8, as_int(counters.skips_stored));
  update.step();
  // Fold the WAL back into the main file so a closed database is a single self-contained file.
  db_.exec("PRAGMA wal_checkpoint(TRUNCATE)");
}

}  // namespace grindid::store
