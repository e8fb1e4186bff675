// The queries of queries.hpp in PostgreSQL's dialect. The schema there is the current one or an
// older version (1 before the advisories, 2 before the estimate skips: read as none, their count
// in runs as NULL); ids sort
// bytewise (COLLATE "C" columns), and status and source_status keep insertion order by row_id,
// as SQLite's rowid.
#include <utility>

#include "pg_connection.hpp"
#include "pg_schema.hpp"
#include "readers.hpp"
#include "row_mapping.hpp"

namespace grindid::store {
namespace {

constexpr const char* kRunColumns =
    "SELECT run_id, started_utc, ended_utc, domain_id, host, logger_config, samples_stored, "
    "estimates_stored, duplicates_ignored, end_state, ";
constexpr const char* kSampleColumns =
    "SELECT run_id, source_id, seq, stamp_s, penetration_m, velocity_mps, force_n, "
    "power_setpoint_w, in_contact, utc_s, epoch FROM samples";
constexpr const char* kEstimateColumns =
    "e.run_id, e.estimator_id, e.algorithm, e.source_id, e.seq, e.stamp_s, e.stiffness, "
    "e.damping, e.exponent, e.stiffness_sd, e.damping_sd, e.exponent_sd, e.predicted_force_n, "
    "e.innovation_n, e.nis, e.flags, e.update_ns, e.epoch";
constexpr const char* kStatusColumns =
    "SELECT run_id, received_utc, estimator_id, algorithm, updates, skipped, rejected, repaired, "
    "samples_received, config_summary, finished, reopened FROM status";
constexpr const char* kTruthColumns =
    "SELECT run_id, source_id, seq_begin, stamp_s, power_setpoint_w, stiffness, damping, "
    "exponent, epoch FROM truth";
constexpr const char* kSourceStatusColumns =
    "SELECT run_id, received_utc, source_id, source_kind, state, origin, samples_published, "
    "quiet_s, epoch, queue_overflows FROM source_status";

// "WHERE ..." for the filter members that apply to a table, with their parameters.
struct Where {
  std::string sql;
  PgParams params;
  template <class Value>  // std::string or std::int64_t
  void add(const std::string& column, const Value& value) {
    add_condition(column + " = $" + std::to_string(params.size() + 1));
    params.add(value);
  }
  void add_condition(const std::string& condition) {
    sql += (sql.empty() ? " WHERE " : " AND ") + condition;
  }
};

Where where_for(const RowFilter& filter, bool with_estimator, bool of_streams = true,
                const std::string& prefix = "") {
  Where where;
  if (filter.run_id) where.add(prefix + "run_id", *filter.run_id);
  if (of_streams && filter.source_id) where.add(prefix + "source_id", *filter.source_id);
  if (of_streams && filter.epoch) {
    where.add(prefix + "epoch", static_cast<std::int64_t>(*filter.epoch));
  }
  if (with_estimator && filter.estimator_id) {
    where.add(prefix + "estimator_id", *filter.estimator_id);
  }
  return where;
}

template <class Row, class Map>
std::vector<Row> rows_of(const PgResult& result, Map map) {
  std::vector<Row> rows;
  rows.reserve(static_cast<std::size_t>(result.rows()));
  for (int i = 0; i < result.rows(); ++i) rows.push_back(map(result.row(i)));
  return rows;
}

class PgReader : public StoreReader {
 public:
  explicit PgReader(const StoreUri& uri)
      : db_(uri, "grindid-reader"),
        version_(check_pg_schema(db_, PgSchemaCheck::kCurrentOrOlder)),
        select_runs_(std::string(kRunColumns) +
                     (version_ >= kVersionOfAdvisories ? "advisories_stored" : "NULL") + ", " +
                     (version_ >= kVersionOfSkips ? "skips_stored" : "NULL") + " FROM runs") {
    // Each query sees what was committed when it ran, as with SQLite: a reader may watch a run
    // being recorded.
  }

  const std::string& location() const override { return db_.location(); }

  std::vector<RunRow> list_runs() override {
    return rows_of<RunRow>(db_.exec(select_runs_ + " ORDER BY run_id"), mapping::run_from<PgRow>);
  }

  std::optional<RunRow> find_run(std::int64_t run_id) override {
    PgParams params;
    params.add(run_id);
    const auto result = db_.exec(select_runs_ + " WHERE run_id = $1", params);
    if (result.rows() == 0) return std::nullopt;
    return mapping::run_from(result.row(0));
  }

  std::vector<SampleRow> read_samples(const RowFilter& filter) override {
    const auto where = where_for(filter, false);
    return rows_of<SampleRow>(
        db_.exec(kSampleColumns + where.sql + " ORDER BY source_id, epoch, seq", where.params),
        mapping::sample_from<PgRow>);
  }

  std::vector<EstimateRow> read_estimates(const RowFilter& filter) override {
    const auto where = where_for(filter, true, true, "e.");
    return rows_of<EstimateRow>(
        db_.exec(std::string("SELECT ") + kEstimateColumns + " FROM estimates e" + where.sql +
                     " ORDER BY e.estimator_id, e.source_id, e.epoch, e.seq",
                 where.params),
        mapping::estimate_from<PgRow>);
  }

  std::vector<StatusRow> read_status(const RowFilter& filter) override {
    const auto where = where_for(filter, true, false);
    return rows_of<StatusRow>(
        db_.exec(kStatusColumns + where.sql + " ORDER BY row_id", where.params),
        mapping::status_from<PgRow>);
  }

  std::vector<TruthRow> read_truth(const RowFilter& filter) override {
    const auto where = where_for(filter, false);
    return rows_of<TruthRow>(
        db_.exec(kTruthColumns + where.sql + " ORDER BY source_id, epoch, seq_begin", where.params),
        mapping::truth_from<PgRow>);
  }

  std::vector<SourceStatusRow> read_source_status(const RowFilter& filter) override {
    const auto where = where_for(filter, false);
    return rows_of<SourceStatusRow>(
        db_.exec(kSourceStatusColumns + where.sql + " ORDER BY row_id", where.params),
        mapping::source_status_from<PgRow>);
  }

  std::vector<AdvisoryRow> read_advisories(const RowFilter& filter) override {
    if (version_ < kVersionOfAdvisories) return {};
    const auto where = where_for(filter, false);
    return rows_of<AdvisoryRow>(
        db_.exec(std::string("SELECT ") + mapping::kAdvisoryColumns + " FROM advisories" +
                     where.sql +
                     // NULLs first, as SQLite orders them
                     " ORDER BY stamp_s NULLS FIRST, source_id, epoch, estimator_id, code",
                 where.params),
        mapping::advisory_from<PgRow>);
  }

  std::vector<SkipRow> read_skips(const RowFilter& filter) override {
    if (version_ < kVersionOfSkips) return {};
    const auto where = where_for(filter, true);
    return rows_of<SkipRow>(
        db_.exec(std::string("SELECT ") + mapping::kSkipColumns + " FROM estimate_skips" +
                     where.sql + " ORDER BY estimator_id, source_id, epoch, first_seq",
                 where.params),
        mapping::skip_from<PgRow>);
  }

  std::int64_t count_samples(const RowFilter& filter) override {
    return count("samples", where_for(filter, false));
  }

  std::int64_t count_in_contact_samples(const RowFilter& filter) override {
    auto where = where_for(filter, false);
    where.add_condition("in_contact <> 0");
    return count("samples", where);
  }

  std::int64_t count_estimates(const RowFilter& filter) override {
    return count("estimates", where_for(filter, true));
  }

  std::vector<StreamKey> list_streams(const RowFilter& filter) override {
    const auto where = where_for(filter, false);
    return rows_of<StreamKey>(
        db_.exec("SELECT DISTINCT source_id, epoch FROM samples" + where.sql +
                     " ORDER BY source_id, epoch",
                 where.params),
        [](const PgRow& row) {
          return StreamKey{row.column_text(0), mapping::as_uint(row.column_int64(1))};
        });
  }

  std::vector<EstimatorInfo> list_estimators(const RowFilter& filter) override {
    const auto where = where_for(filter, true);
    auto estimators = rows_of<EstimatorInfo>(
        db_.exec("SELECT estimator_id, MAX(algorithm), source_id, COUNT(*), epoch FROM estimates" +
                     where.sql +
                     " GROUP BY estimator_id, source_id, epoch"
                     " ORDER BY estimator_id, source_id, epoch",
                 where.params),
        [](const PgRow& row) {
          return EstimatorInfo{row.column_text(0), row.column_text(1), row.column_text(2),
                               row.column_int64(3), mapping::as_uint(row.column_int64(4))};
        });
    return with_skips(std::move(estimators), read_skips(filter));
  }

  std::vector<EstimateWithSample> read_estimate_series(
      const std::string& estimator_id, const std::string& source_id,
      std::optional<std::int64_t> run_id, std::optional<std::uint64_t> epoch) override {
    const auto where =
        where_for(RowFilter{run_id, source_id, estimator_id, epoch}, true, true, "e.");
    // An estimate answers the sample of its stream: (source_id, epoch, seq).
    const auto result =
        db_.exec(std::string("SELECT ") + kEstimateColumns +
                     ", s.power_setpoint_w, s.in_contact, CASE WHEN s.seq IS NULL THEN 0 ELSE 1 END"
                     " FROM estimates e LEFT JOIN samples s ON s.source_id = e.source_id AND"
                     " s.epoch = e.epoch AND s.seq = e.seq" +
                     where.sql + " ORDER BY e.epoch, e.seq",
                 where.params);
    return rows_of<EstimateWithSample>(result, [](const PgRow& row) {
      EstimateWithSample point;
      point.estimate = mapping::estimate_from(row);
      point.power_setpoint_w = row.column_double(mapping::kEstimateColumnCount);
      point.in_contact = row.column_int64(mapping::kEstimateColumnCount + 1) != 0;
      point.has_sample = row.column_int64(mapping::kEstimateColumnCount + 2) != 0;
      return point;
    });
  }

 private:
  std::int64_t count(const char* table, const Where& where) {
    const auto result =
        db_.exec(std::string("SELECT COUNT(*) FROM ") + table + where.sql, where.params);
    return result.rows() == 0 ? 0 : result.row(0).column_int64(0);
  }

  PgConnection db_;
  // The schema versions that added the advisories and the estimate skips (pg_schema.cpp).
  static constexpr int kVersionOfAdvisories = 2;
  static constexpr int kVersionOfSkips = 3;
  int version_;              // check_pg_schema's
  std::string select_runs_;  // the counts a database of an older version lacks as NULL
};

}  // namespace

std::unique_ptr<StoreReader> open_pg_reader(const StoreUri& uri) {
  return std::make_unique<PgReader>(uri);
}

}  // namespace grindid::store
