#include "pg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <variant>

#include "grindid/store/utc_clock.hpp"
#include "pg_schema.hpp"
#include "row_mapping.hpp"

namespace grindid::store {
namespace {

constexpr const char* kRunLockSpace = "7342062";  // advisory lock class of the run locks

// How one table's rows go in. All by COPY (the fastest way into PostgreSQL); a keyed table's rows
// are copied into a session-private staging table first and moved on with INSERT ... SELECT ...
// ON CONFLICT DO NOTHING, whose RETURNING names the rows actually inserted (the others were
// duplicates). COPY cannot skip a conflicting row by itself.
struct TableSql {
  const char* table;
  const char* columns;
  const char* key;  // the unique key's columns; nullptr for a table without one
  int key_columns;
};

constexpr TableSql kSampleTable{"samples",
                                "run_id, source_id, seq, stamp_s, penetration_m, velocity_mps, "
                                "force_n, power_setpoint_w, in_contact, utc_s, epoch",
                                "source_id, epoch, seq", 3};
constexpr TableSql kEstimateTable{
    "estimates",
    "run_id, estimator_id, algorithm, source_id, seq, stamp_s, stiffness, damping, exponent, "
    "stiffness_sd, damping_sd, exponent_sd, predicted_force_n, innovation_n, nis, flags, "
    "update_ns, epoch",
    "estimator_id, source_id, epoch, seq", 4};
constexpr TableSql kStatusTable{"status",
                                "run_id, received_utc, estimator_id, algorithm, updates, skipped, "
                                "rejected, repaired, samples_received, config_summary, finished, "
                                "reopened",
                                nullptr, 0};
constexpr TableSql kTruthTable{"truth",
                               "run_id, source_id, seq_begin, stamp_s, power_setpoint_w, "
                               "stiffness, damping, exponent, epoch",
                               "source_id, epoch, seq_begin", 3};
constexpr TableSql kSourceStatusTable{"source_status",
                                      "run_id, received_utc, source_id, source_kind, state, "
                                      "origin, samples_published, quiet_s, epoch, queue_overflows",
                                      nullptr, 0};
// The key as RETURNING gives it back: stamp_s as the hex of its IEEE bits (exact, where the
// server's decimal text of a double need not be this program's).
constexpr TableSql kAdvisoryTable{
    "advisories", mapping::kAdvisoryColumns,
    "source_id, epoch, estimator_id, code, encode(float8send(stamp_s), 'hex')", 5};
constexpr TableSql kSkipTable{"estimate_skips", mapping::kSkipColumns, mapping::kSkipKey, 5};
constexpr const TableSql* kKeyedTables[] = {&kSampleTable, &kEstimateTable, &kTruthTable,
                                            &kAdvisoryTable, &kSkipTable};

const TableSql& sql_of(const SampleRow&) {
  return kSampleTable;
}
const TableSql& sql_of(const EstimateRow&) {
  return kEstimateTable;
}
const TableSql& sql_of(const StatusRow&) {
  return kStatusTable;
}
const TableSql& sql_of(const TruthRow&) {
  return kTruthTable;
}
const TableSql& sql_of(const SourceStatusRow&) {
  return kSourceStatusTable;
}
const TableSql& sql_of(const AdvisoryRow&) {
  return kAdvisoryTable;
}
const TableSql& sql_of(const SkipRow&) {
  return kSkipTable;
}

std::string staging_of(const TableSql& sql) {
  return std::string("staged_") + sql.table;
}

// Values in the order of the column lists above.
void add_values(PgCopyText& p, std::int64_t run_id, const SampleRow& r) {
  p.add(run_id).add(r.source_id).add(r.seq).add(r.stamp_s).add(r.penetration_m);
  p.add(r.velocity_mps).add(r.force_n).add(r.power_setpoint_w);
  p.add(std::int64_t{r.in_contact ? 1 : 0}).add(r.utc_s).add(r.epoch);
}
void add_values(PgCopyText& p, std::int64_t run_id, const EstimateRow& r) {
  p.add(run_id).add(r.estimator_id).add(r.algorithm).add(r.source_id).add(r.seq).add(r.stamp_s);
  p.add(r.stiffness).add(r.damping).add(r.exponent).add(r.stiffness_sd).add(r.damping_sd);
  p.add(r.exponent_sd).add(r.predicted_force_n).add(r.innovation_n).add(r.nis);
  p.add(std::int64_t{r.flags}).add(std::int64_t{r.update_ns}).add(r.epoch);
}
void add_values(PgCopyText& p, std::int64_t run_id, const StatusRow& r) {
  p.add(run_id).add(r.received_utc).add(r.estimator_id).add(r.algorithm).add(r.updates);
  p.add(r.skipped).add(r.rejected).add(r.repaired).add(r.samples_received).add(r.config_summary);
  p.add(std::int64_t{r.finished ? 1 : 0}).add(r.reopened);
}
void add_values(PgCopyText& p, std::int64_t run_id, const TruthRow& r) {
  p.add(run_id).add(r.source_id).add(r.seq_begin).add(r.stamp_s).add(r.power_setpoint_w);
  p.add(r.stiffness).add(r.damping).add(r.exponent).add(r.epoch);
}
void add_values(PgCopyText& p, std::int64_t run_id, const SourceStatusRow& r) {
  p.add(run_id).add(r.received_utc).add(r.source_id).add(r.source_kind).add(r.state);
  p.add(r.origin).add(r.samples_published).add(r.quiet_s).add(r.epoch).add(r.queue_overflows);
}
void add_values(PgCopyText& p, std::int64_t run_id, const AdvisoryRow& r) {
  p.add(run_id).add(r.received_utc).add(r.source_id).add(r.epoch).add(r.estimator_id);
  p.add(r.stamp_s).add(r.severity).add(r.code).add(r.message).add(r.value).add(r.reference);
  p.add(r.limit);
}
void add_values(PgCopyText& p, std::int64_t run_id, const SkipRow& r) {
  p.add(run_id).add(r.estimator_id).add(r.algorithm).add(r.source_id).add(r.epoch);
  p.add(r.first_seq).add(r.count).add(std::int64_t{r.flags});
}

// The unique key as the RETURNING clause gives it back, columns joined by a unit separator.
constexpr char kSeparator = '\x1f';
std::string join(std::initializer_list<std::string> parts) {
  std::string key;
  for (const auto& part : parts) key += (key.empty() ? "" : std::string(1, kSeparator)) + part;
  return key;
}
std::string text(std::uint64_t value) {
  return std::to_string(static_cast<std::int64_t>(value));
}
std::string key_of(const SampleRow& r) {
  return join({r.source_id, text(r.epoch), text(r.seq)});
}
std::string key_of(const EstimateRow& r) {
  return join({r.estimator_id, r.source_id, text(r.epoch), text(r.seq)});
}
std::string key_of(const TruthRow& r) {
  return join({r.source_id, text(r.epoch), text(r.seq_begin)});
}
// encode(float8send(x), 'hex'): the 8 bytes big-endian in lowercase hex; NULL (a non-finite
// value, PgCopyText) reads as "".
std::string bits_text(double value) {
  if (!std::isfinite(value)) return {};
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(bits));
  return hex;
}
std::string key_of(const AdvisoryRow& r) {
  return join({r.source_id, text(r.epoch), r.estimator_id, r.code, bits_text(r.stamp_s)});
}
std::string key_of(const SkipRow& r) {
  return join({r.estimator_id, r.source_id, text(r.epoch), text(r.first_seq), text(r.count)});
}
std::string key_of(const StatusRow&) {
  return {};
}
std::string key_of(const SourceStatusRow&) {
  return {};
}

// Copies rows of one table in and tallies each: a keyed row is stored when its key came back
// (the first of equal keys claims it), else it is a duplicate.
template <class Row>
void insert_rows(PgConnection& db, std::int64_t run_id, const std::vector<const Row*>& rows,
                 BatchTally& tally) {
  if (rows.empty()) return;
  const TableSql& sql = sql_of(*rows.front());
  PgCopyText copy;
  for (const Row* row : rows) {
    add_values(copy, run_id, *row);
    copy.end_row();
  }
  if (!sql.key) {
    db.copy_in(std::string("COPY ") + sql.table + "(" + sql.columns + ") FROM STDIN", copy.text());
    for (const Row* row : rows) tally.count(*row, true);
    return;
  }
  const std::string staging = staging_of(sql);
  db.copy_in("COPY " + staging + "(" + sql.columns + ") FROM STDIN", copy.text());
  const auto result =
      db.exec(std::string("INSERT INTO ") + sql.table + "(" + sql.columns + ") SELECT " +
              sql.columns + " FROM " + staging + " ON CONFLICT DO NOTHING RETURNING " + sql.key);
  db.exec("TRUNCATE " + staging);
  std::unordered_map<std::string, int> inserted;  // key -> rows of it still unclaimed
  for (int r = 0; r < result.rows(); ++r) {
    const auto row = result.row(r);
    std::string key;
    for (int c = 0; c < sql.key_columns; ++c) {
      key += (c == 0 ? "" : std::string(1, kSeparator)) + row.column_text(c);
    }
    ++inserted[key];
  }
  for (const Row* row : rows) {
    auto found = inserted.find(key_of(*row));
    const bool stored = found != inserted.end() && found->second > 0;
    if (stored) --found->second;
    tally.count(*row, stored);
  }
}

}  // namespace

PgStoreWriter::PgStoreWriter(const StoreUri& uri) : db_(uri, "grindid-logger") {
  create_pg_schema(db_);
  prepare_session();
}

void PgStoreWriter::prepare_session() {
  // Temporary: private to this connection, gone with it (and recreated after a reconnect).
  for (const TableSql* sql : kKeyedTables) {
    db_.exec("CREATE TEMPORARY TABLE IF NOT EXISTS " + staging_of(*sql) + " (LIKE " + sql->table +
             ")");
  }
  if (run_id_ != 0) lock_run();
}

// Runs still open whose advisory lock nobody holds lost their recorder: closed as crashed with
// the rows they committed (as in SQLite). A live recorder holds its lock, so its run is left alone.
std::int64_t PgStoreWriter::close_crashed_runs() {
  PgParams params;
  params.add(std::string(kRunCrashed));
  const auto closed = db_.exec(
      std::string("UPDATE runs SET end_state = $1, "
                  "samples_stored = (SELECT COUNT(*) FROM samples s WHERE s.run_id = runs.run_id), "
                  "estimates_stored = "
                  "(SELECT COUNT(*) FROM estimates e WHERE e.run_id = runs.run_id), "
                  "advisories_stored = "
                  "(SELECT COUNT(*) FROM advisories a WHERE a.run_id = runs.run_id), "
                  "skips_stored = "
                  "(SELECT COUNT(*) FROM estimate_skips k WHERE k.run_id = runs.run_id) "
                  "WHERE ended_utc IS NULL AND end_state IS NULL AND pg_try_advisory_lock(") +
          kRunLockSpace + ", run_id::integer) RETURNING run_id",
      params);
  db_.exec("SELECT pg_advisory_unlock_all()");
  return closed.rows();
}

std::int64_t PgStoreWriter::open_run(const RunStart& run) {
  PgParams params;
  params.add(utc_now_iso8601());
  if (run.domain_id) {
    params.add(std::int64_t{*run.domain_id});
  } else {
    params.add_null();
  }
  params.add(run.host.empty() ? host_name() : run.host).add(run.logger_config);
  const auto result = db_.exec(
      "INSERT INTO runs(started_utc, domain_id, host, logger_config) VALUES($1, $2, $3, $4) "
      "RETURNING run_id",
      params);
  run_id_ = result.row(0).column_int64(0);
  lock_run();
  return run_id_;
}

void PgStoreWriter::lock_run() {
  PgParams params;
  params.add(run_id_);
  db_.exec(std::string("SELECT pg_try_advisory_lock(") + kRunLockSpace + ", $1::integer)", params);
}

void PgStoreWriter::reconnect_if_lost() {
  if (db_.ensure_connected()) prepare_session();
}

void PgStoreWriter::write_batch(std::int64_t run_id, const std::deque<StoredRow>& rows,
                                std::size_t count, BatchTally& tally) {
  reconnect_if_lost();
  // One COPY per table: the rows of a table keep their order.
  std::vector<const SampleRow*> samples;
  std::vector<const EstimateRow*> estimates;
  std::vector<const StatusRow*> status;
  std::vector<const TruthRow*> truth;
  std::vector<const SourceStatusRow*> source_status;
  std::vector<const AdvisoryRow*> advisories;
  std::vector<const SkipRow*> skips;
  for (std::size_t i = 0; i < count; ++i) {
    std::visit(
        [&](const auto& row) {
          using T = std::decay_t<decltype(row)>;
          if constexpr (std::is_same_v<T, SampleRow>) {
            samples.push_back(&row);
          } else if constexpr (std::is_same_v<T, EstimateRow>) {
            estimates.push_back(&row);
          } else if constexpr (std::is_same_v<T, StatusRow>) {
            status.push_back(&row);
          } else if constexpr (std::is_same_v<T, TruthRow>) {
            truth.push_back(&row);
          } else if constexpr (std::is_same_v<T, SourceStatusRow>) {
            source_status.push_back(&row);
          } else if constexpr (std::is_same_v<T, AdvisoryRow>) {
            advisories.push_back(&row);
          } else {
            static_assert(std::is_same_v<T, SkipRow>, "a row type without a table");
            skips.push_back(&row);
          }
        },
        rows[i]);
  }
  try {
    db_.exec("BEGIN");
    insert_rows(db_, run_id, samples, tally);
    insert_rows(db_, run_id, estimates, tally);
    insert_rows(db_, run_id, status, tally);
    insert_rows(db_, run_id, truth, tally);
    insert_rows(db_, run_id, source_status, tally);
    insert_rows(db_, run_id, advisories, tally);
    insert_rows(db_, run_id, skips, tally);
    db_.exec("COMMIT");
  } catch (const StoreError&) {
    db_.rollback_quietly();
    throw;
  }
}

void PgStoreWriter::close_run(std::int64_t run_id, const WriterCounters& counters) {
  reconnect_if_lost();
  PgParams params;
  params.add(utc_now_iso8601()).add(counters.samples_stored).add(counters.estimates_stored);
  params.add(counters.duplicates()).add(std::string(kRunStopped)).add(run_id);
  params.add(counters.advisories_stored).add(counters.skips_stored);
  db_.exec(
      "UPDATE runs SET ended_utc = $1, samples_stored = $2, estimates_stored = $3, "
      "duplicates_ignored = $4, end_state = $5, advisories_stored = $7, skips_stored = $8 "
      "WHERE run_id = $6",
      params);
  db_.exec("SELECT pg_advisory_unlock_all()");
  // Fresh statistics for the report that usually follows: on a new database autovacuum has not
  // analysed the tables yet, and the planner, taking them for empty, joins estimates to samples
  // by scanning samples once per estimate (minutes instead of a second). ANALYZE samples a
  // bounded number of rows, so this stays cheap on a plant's large tables. The run is closed
  // already: a failure here costs only the speed-up.
  try {
    db_.exec("ANALYZE samples, estimates");
  } catch (const StoreError&) {
  }
}

}  // namespace grindid::store
