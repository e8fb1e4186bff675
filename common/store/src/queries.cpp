#include "grindid/store/queries.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <tuple>

#include "grindid/store/schema.hpp"
#include "row_mapping.hpp"

namespace grindid::store {
namespace {

using mapping::as_uint;

std::int64_t as_int(std::uint64_t value) {
  return static_cast<std::int64_t>(value);
}

// Builds "WHERE ..." for the filter members that apply to a table, binding by name.
struct Where {
  std::string sql;
  void add(const std::string& condition) { sql += (sql.empty() ? " WHERE " : " AND ") + condition; }
};

// A table's epoch column, or 0 for a file written before epochs existed and not yet migrated
// (read-only readers do not migrate; every stream then had one epoch, stored as 0 since).
std::string epoch_of(Database& db, const std::string& table, const std::string& prefix = "") {
  // Not the literal 0: in ORDER BY that would mean the first column.
  return table_has_column(db, table, "epoch") ? prefix + "epoch"
                                              : std::string("CAST(0 AS INTEGER)");
}

// epoch_column: the table's epoch expression (epoch_of), empty for a table without streams.
Where where_for(const RowFilter& filter, bool with_estimator, bool with_source = true,
                const std::string& prefix = "", const std::string& epoch_column = "") {
  Where where;
  if (filter.run_id) where.add(prefix + "run_id = :run");
  if (with_source && filter.source_id) where.add(prefix + "source_id = :source");
  if (!epoch_column.empty() && filter.epoch) where.add(epoch_column + " = :epoch");
  if (with_estimator && filter.estimator_id) where.add(prefix + "estimator_id = :estimator");
  return where;
}

// Binds the filter members that the SQL names (:run, :source, :epoch, :estimator).
Statement prepare_filtered(Database& db, const std::string& sql, const RowFilter& filter) {
  Statement statement = db.prepare(sql);
  auto bind_if_named = [&statement](const char* name, const auto& value) {
    if (const int index = statement.parameter_index(name); index > 0) statement.bind(index, value);
  };
  if (filter.run_id) bind_if_named(":run", *filter.run_id);
  if (filter.source_id) bind_if_named(":source", *filter.source_id);
  if (filter.epoch) bind_if_named(":epoch", as_int(*filter.epoch));
  if (filter.estimator_id) bind_if_named(":estimator", *filter.estimator_id);
  return statement;
}

std::int64_t count(Database& db, const std::string& sql, const RowFilter& filter) {
  auto statement = prepare_filtered(db, sql, filter);
  if (!statement.step()) return 0;
  return statement.column_int64(0);
}

// A file written before runs.end_state, runs.advisories_stored or runs.skips_stored existed is
// read with that column as NULL.
std::string select_runs(Database& db) {
  auto column_or_null = [&db](const char* column) {
    return table_has_column(db, "runs", column) ? std::string(column) : std::string("NULL");
  };
  return "SELECT run_id, started_utc, ended_utc, domain_id, host, logger_config, "
         "samples_stored, estimates_stored, duplicates_ignored, " +
         column_or_null("end_state") + ", " + column_or_null("advisories_stored") + ", " +
         column_or_null("skips_stored") + " FROM runs";
}

int severity_rank(const std::string& severity) {
  if (severity == "info") return 0;
  if (severity == "warning") return 1;
  if (severity == "alarm") return 2;
  return 3;
}

// The estimate columns of `e`, the epoch (epoch_of) last.
std::string estimate_columns(Database& db) {
  return "e.run_id, e.estimator_id, e.algorithm, e.source_id, e.seq, e.stamp_s, e.stiffness, "
         "e.damping, e.exponent, e.stiffness_sd, e.damping_sd, e.exponent_sd, "
         "e.predicted_force_n, e.innovation_n, e.nis, e.flags, e.update_ns, " +
         epoch_of(db, "estimates", "e.");
}
// Skip rows of one series: one estimator's answers to one stream (source and epoch).
bool same_series(const SkipRow& a, const SkipRow& b) {
  return a.estimator_id == b.estimator_id && a.source_id == b.source_id && a.epoch == b.epoch;
}

// The samples the skip rows [first, last) cover, each once. Ordered by (estimator, stream,
// first_seq): a run overlapping the one before it in the same series adds only its part beyond
// that one's end.
std::int64_t covered_in(std::vector<SkipRow>::const_iterator first,
                        std::vector<SkipRow>::const_iterator last) {
  std::int64_t covered = 0;
  const SkipRow* previous = nullptr;
  std::uint64_t end = 0;  // one past the last seq covered in previous's series
  for (auto it = first; it != last; ++it) {
    const auto& skip = *it;
    const bool continues = previous && same_series(skip, *previous);
    const std::uint64_t begin = continues ? std::max(skip.first_seq, end) : skip.first_seq;
    const std::uint64_t run_end = skip.first_seq + skip.count;
    if (run_end > begin) covered += static_cast<std::int64_t>(run_end - begin);
    end = continues ? std::max(end, run_end) : run_end;
    previous = &skip;
  }
  return covered;
}

}  // namespace

std::vector<RunRow> list_runs(Database& db) {
  auto statement = db.prepare(select_runs(db) + " ORDER BY run_id");
  std::vector<RunRow> runs;
  while (statement.step()) runs.push_back(mapping::run_from(statement));
  return runs;
}

std::optional<RunRow> find_run(Database& db, std::int64_t run_id) {
  auto statement = db.prepare(select_runs(db) + " WHERE run_id = ?1");
  statement.bind(1, run_id);
  if (!statement.step()) return std::nullopt;
  return mapping::run_from(statement);
}

std::vector<SampleRow> read_samples(Database& db, const RowFilter& filter) {
  const auto epoch = epoch_of(db, "samples");
  const auto where = where_for(filter, false, true, "", epoch);
  // A file written before samples.utc_s existed is read with that column as NULL (NaN).
  const char* utc_column = table_has_column(db, "samples", "utc_s") ? "utc_s" : "NULL";
  auto statement = prepare_filtered(
      db,
      std::string("SELECT run_id, source_id, seq, stamp_s, penetration_m, velocity_mps, force_n, "
                  "power_setpoint_w, in_contact, ") +
          utc_column + ", " + epoch + " FROM samples" + where.sql + " ORDER BY source_id, " +
          epoch + ", seq",
      filter);
  std::vector<SampleRow> rows;
  while (statement.step()) rows.push_back(mapping::sample_from(statement));
  return rows;
}

std::vector<EstimateRow> read_estimates(Database& db, const RowFilter& filter) {
  const auto epoch = epoch_of(db, "estimates", "e.");
  const auto where = where_for(filter, true, true, "e.", epoch);
  auto statement =
      prepare_filtered(db,
                       "SELECT " + estimate_columns(db) + " FROM estimates e" + where.sql +
                           " ORDER BY e.estimator_id, e.source_id, " + epoch + ", e.seq",
                       filter);
  std::vector<EstimateRow> rows;
  while (statement.step()) rows.push_back(mapping::estimate_from(statement));
  return rows;
}

std::vector<StatusRow> read_status(Database& db, const RowFilter& filter) {
  const auto where = where_for(filter, true, false);
  // A file written before status.reopened existed is read with that column as NULL (none).
  const std::string reopened_column =
      table_has_column(db, "status", "reopened") ? "reopened" : "NULL";
  auto statement = prepare_filtered(
      db,
      "SELECT run_id, received_utc, estimator_id, algorithm, updates, skipped, rejected, "
      "repaired, samples_received, config_summary, finished, " +
          reopened_column + " FROM status" + where.sql + " ORDER BY rowid",
      filter);
  std::vector<StatusRow> rows;
  while (statement.step()) rows.push_back(mapping::status_from(statement));
  return rows;
}

std::vector<TruthRow> read_truth(Database& db, const RowFilter& filter) {
  const auto epoch = epoch_of(db, "truth");
  const auto where = where_for(filter, false, true, "", epoch);
  auto statement = prepare_filtered(db,
                                    "SELECT run_id, source_id, seq_begin, stamp_s, "
                                    "power_setpoint_w, stiffness, damping, exponent, " +
                                        epoch + " FROM truth" + where.sql +
                                        " ORDER BY source_id, " + epoch + ", seq_begin",
                                    filter);
  std::vector<TruthRow> rows;
  while (statement.step()) rows.push_back(mapping::truth_from(statement));
  return rows;
}

std::vector<SourceStatusRow> read_source_status(Database& db, const RowFilter& filter) {
  if (!table_has_column(db, "source_status", "state")) return {};
  const auto epoch = epoch_of(db, "source_status");
  const auto where = where_for(filter, false, true, "", epoch);
  const std::string overflows =
      table_has_column(db, "source_status", "queue_overflows") ? "queue_overflows" : "NULL";
  auto statement = prepare_filtered(
      db,
      "SELECT run_id, received_utc, source_id, source_kind, state, origin, samples_published, "
      "quiet_s, " +
          epoch + ", " + overflows + " FROM source_status" + where.sql + " ORDER BY rowid",
      filter);
  std::vector<SourceStatusRow> rows;
  while (statement.step()) rows.push_back(mapping::source_status_from(statement));
  return rows;
}

std::vector<AdvisoryRow> read_advisories(Database& db, const RowFilter& filter) {
  if (!table_has_column(db, "advisories", "code")) return {};
  const auto where = where_for(filter, false, true, "", "epoch");
  auto statement =
      prepare_filtered(db,
                       std::string("SELECT ") + mapping::kAdvisoryColumns + " FROM advisories" +
                           where.sql + " ORDER BY stamp_s, source_id, epoch, estimator_id, code",
                       filter);
  std::vector<AdvisoryRow> rows;
  while (statement.step()) rows.push_back(mapping::advisory_from(statement));
  return rows;
}

std::vector<SkipRow> read_skips(Database& db, const RowFilter& filter) {
  if (!table_has_column(db, "estimate_skips", "first_seq")) return {};
  const auto where = where_for(filter, true, true, "", "epoch");
  auto statement =
      prepare_filtered(db,
                       std::string("SELECT ") + mapping::kSkipColumns + " FROM estimate_skips" +
                           where.sql + " ORDER BY estimator_id, source_id, epoch, first_seq",
                       filter);
  std::vector<SkipRow> rows;
  while (statement.step()) rows.push_back(mapping::skip_from(statement));
  return rows;
}

std::vector<AdvisoryCount> count_advisories(const std::vector<AdvisoryRow>& advisories) {
  std::vector<AdvisoryCount> counts;
  for (const auto& advisory : advisories) {
    auto it = std::find_if(counts.begin(), counts.end(), [&](const AdvisoryCount& c) {
      return c.code == advisory.code && c.severity == advisory.severity;
    });
    if (it == counts.end()) it = counts.insert(counts.end(), {advisory.code, advisory.severity, 0});
    ++it->count;
  }
  std::sort(counts.begin(), counts.end(), [](const AdvisoryCount& a, const AdvisoryCount& b) {
    return std::make_tuple(a.code, severity_rank(a.severity), a.severity) <
           std::make_tuple(b.code, severity_rank(b.severity), b.severity);
  });
  return counts;
}

std::vector<SourceStatusRow> truncated_sources(Database& db, const RowFilter& filter) {
  return truncated_sources(read_source_status(db, filter));
}

std::vector<SourceStatusRow> truncated_sources(std::vector<SourceStatusRow> source_status) {
  // Per stream: an epoch cut off stays cut off when its source restarts as a new epoch.
  std::map<std::pair<std::string, std::uint64_t>, SourceStatusRow> last;
  for (auto& row : source_status) {
    last[{row.source_id, row.epoch}] = std::move(row);
  }
  std::vector<SourceStatusRow> truncated;
  for (auto& [source, row] : last) {
    if (row.state == "silent" || row.state == "lost") truncated.push_back(std::move(row));
  }
  return truncated;
}

std::string describe_truncation(const SourceStatusRow& last) {
  std::string text = "stream cut off: the source went " + last.state + " without FINISHED";
  if (last.samples_published) {
    text += " (" + std::to_string(*last.samples_published) + " published by its last status)";
  }
  return text;
}

std::int64_t count_samples(Database& db, const RowFilter& filter) {
  return count(db,
               "SELECT COUNT(*) FROM samples" +
                   where_for(filter, false, true, "", epoch_of(db, "samples")).sql,
               filter);
}

std::int64_t count_in_contact_samples(Database& db, const RowFilter& filter) {
  auto where = where_for(filter, false, true, "", epoch_of(db, "samples"));
  where.add("in_contact != 0");
  return count(db, "SELECT COUNT(*) FROM samples" + where.sql, filter);
}

std::int64_t count_estimates(Database& db, const RowFilter& filter) {
  return count(db,
               "SELECT COUNT(*) FROM estimates" +
                   where_for(filter, true, true, "", epoch_of(db, "estimates")).sql,
               filter);
}

std::int64_t count_skipped_samples(Database& db, const RowFilter& filter) {
  return covered_samples(read_skips(db, filter));
}

std::int64_t covered_samples(const std::vector<SkipRow>& skips) {
  return covered_in(skips.begin(), skips.end());
}

std::int64_t count_answered(Database& db, const RowFilter& filter) {
  return count_estimates(db, filter) + count_skipped_samples(db, filter);
}

std::vector<std::string> list_sources(Database& db, const RowFilter& filter) {
  auto statement = prepare_filtered(
      db,
      "SELECT DISTINCT source_id FROM samples" +
          where_for(filter, false, true, "", epoch_of(db, "samples")).sql + " ORDER BY source_id",
      filter);
  std::vector<std::string> sources;
  while (statement.step()) sources.push_back(statement.column_text(0));
  return sources;
}

std::vector<StreamKey> list_streams(Database& db, const RowFilter& filter) {
  const auto epoch = epoch_of(db, "samples");
  auto statement = prepare_filtered(db,
                                    "SELECT DISTINCT source_id, " + epoch + " FROM samples" +
                                        where_for(filter, false, true, "", epoch).sql +
                                        " ORDER BY source_id, " + epoch,
                                    filter);
  std::vector<StreamKey> streams;
  while (statement.step()) {
    streams.push_back({statement.column_text(0), as_uint(statement.column_int64(1))});
  }
  return streams;
}

std::vector<EstimatorInfo> list_estimators(Database& db, const RowFilter& filter) {
  const auto epoch = epoch_of(db, "estimates");
  auto statement = prepare_filtered(
      db,
      "SELECT estimator_id, MAX(algorithm), source_id, COUNT(*), " + epoch + " FROM estimates" +
          where_for(filter, true, true, "", epoch).sql + " GROUP BY estimator_id, source_id, " +
          epoch + " ORDER BY estimator_id, source_id, " + epoch,
      filter);
  std::vector<EstimatorInfo> estimators;
  while (statement.step()) {
    estimators.push_back({statement.column_text(0), statement.column_text(1),
                          statement.column_text(2), statement.column_int64(3),
                          as_uint(statement.column_int64(4))});
  }
  return with_skips(std::move(estimators), read_skips(db, filter));
}

std::vector<EstimatorInfo> with_skips(std::vector<EstimatorInfo> estimators,
                                      const std::vector<SkipRow>& skips) {
  auto key = [](const EstimatorInfo& e) {
    return std::make_tuple(std::cref(e.estimator_id), std::cref(e.source_id), e.epoch);
  };
  // skips in read_skips order: the rows of one series are consecutive.
  for (auto first = skips.begin(); first != skips.end();) {
    const auto end =
        std::find_if(first, skips.end(), [&](const SkipRow& k) { return !same_series(k, *first); });
    EstimatorInfo of_skip{first->estimator_id, first->algorithm, first->source_id, 0, first->epoch};
    auto it = std::lower_bound(estimators.begin(), estimators.end(), of_skip,
                               [&](const auto& a, const auto& b) { return key(a) < key(b); });
    if (it == estimators.end() || key(*it) != key(of_skip)) {
      it = estimators.insert(it, std::move(of_skip));
    }
    it->skipped_samples = covered_in(first, end);
    first = end;
  }
  return estimators;
}

std::vector<EstimateRow> skipped_estimates(const std::vector<EstimateRow>& estimates,
                                           const std::vector<SkipRow>& skips) {
  std::vector<EstimateRow> answers;
  for (const auto& skip : skips) {
    EstimateRow held;
    held.run_id = skip.run_id;
    held.estimator_id = skip.estimator_id;
    held.algorithm = skip.algorithm;
    held.source_id = skip.source_id;
    held.epoch = skip.epoch;
    const auto after =
        std::lower_bound(estimates.begin(), estimates.end(), skip.first_seq,
                         [](const EstimateRow& e, std::uint64_t seq) { return e.seq < seq; });
    if (after != estimates.begin()) {
      const EstimateRow& before = *std::prev(after);
      held.stiffness = before.stiffness;
      held.damping = before.damping;
      held.exponent = before.exponent;
      held.stiffness_sd = before.stiffness_sd;
      held.damping_sd = before.damping_sd;
      held.exponent_sd = before.exponent_sd;
    }
    held.innovation_n = 0.0;
    held.nis = 0.0;
    held.flags = skip.flags;
    for (std::uint64_t i = 0; i < skip.count; ++i) {
      held.seq = skip.first_seq + i;
      // Once per sample: the runs of a restarted estimator may overlap.
      if (!answers.empty() && answers.back().estimator_id == held.estimator_id &&
          answers.back().seq >= held.seq) {
        continue;
      }
      answers.push_back(held);
    }
  }
  return answers;
}

std::vector<EstimateWithSample> read_estimate_series(Database& db, const std::string& estimator_id,
                                                     const std::string& source_id,
                                                     std::optional<std::int64_t> run_id,
                                                     std::optional<std::uint64_t> epoch) {
  RowFilter filter{run_id, source_id, estimator_id, epoch};
  const auto estimate_epoch = epoch_of(db, "estimates", "e.");
  const auto where = where_for(filter, true, true, "e.", estimate_epoch);
  // An estimate answers the sample of its stream: (source_id, epoch, seq).
  auto statement = prepare_filtered(
      db,
      "SELECT " + estimate_columns(db) +
          ", s.power_setpoint_w, s.in_contact, s.seq IS NOT NULL FROM estimates e"
          " LEFT JOIN samples s ON s.source_id = e.source_id AND " +
          epoch_of(db, "samples", "s.") + " = " + estimate_epoch + " AND s.seq = e.seq" +
          where.sql + " ORDER BY " + estimate_epoch + ", e.seq",
      filter);
  std::vector<EstimateWithSample> series;
  while (statement.step()) {
    EstimateWithSample point;
    point.estimate = mapping::estimate_from(statement);
    point.power_setpoint_w = statement.column_double(mapping::kEstimateColumnCount);
    point.in_contact = statement.column_int64(mapping::kEstimateColumnCount + 1) != 0;
    point.has_sample = statement.column_int64(mapping::kEstimateColumnCount + 2) != 0;
    series.push_back(std::move(point));
  }
  return series;
}

std::string integrity_check(Database& db) {
  auto statement = db.prepare("PRAGMA integrity_check");
  if (!statement.step()) return "no result";
  return statement.column_text(0);
}

}  // namespace grindid::store
