// Read queries over a recorded database (reports, the demo summary, the tests).
// All results are ordered: samples/truth by (source_id, epoch, seq), estimates by
// (estimator_id, source_id, epoch, seq), runs by run_id, status by insertion. A stream is
// (source_id, epoch); a file written before epochs existed reads as epoch 0 throughout.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grindid/store/database.hpp"
#include "grindid/store/rows.hpp"

namespace grindid::store {

// Empty members match everything. estimator_id only applies to estimates, estimate_skips and
// status, epoch to the tables of streams (samples, estimates, truth, source_status, advisories,
// estimate_skips).
struct RowFilter {
  std::optional<std::int64_t> run_id;
  std::optional<std::string> source_id;
  std::optional<std::string> estimator_id;
  std::optional<std::uint64_t> epoch;
};

// One stream: a source's samples from one start.
struct StreamKey {
  std::string source_id;
  std::uint64_t epoch = 0;
  bool operator==(const StreamKey& other) const {
    return source_id == other.source_id && epoch == other.epoch;
  }
};

std::vector<RunRow> list_runs(Database& db);
std::optional<RunRow> find_run(Database& db, std::int64_t run_id);

std::vector<SampleRow> read_samples(Database& db, const RowFilter& filter = {});
std::vector<EstimateRow> read_estimates(Database& db, const RowFilter& filter = {});
std::vector<StatusRow> read_status(Database& db, const RowFilter& filter = {});
std::vector<TruthRow> read_truth(Database& db, const RowFilter& filter = {});
// In insertion order; empty for a file written before the table existed.
std::vector<SourceStatusRow> read_source_status(Database& db, const RowFilter& filter = {});

// Ordered by stamp_s, then source_id, epoch, estimator_id, code; empty for a file written
// before the table existed.
std::vector<AdvisoryRow> read_advisories(Database& db, const RowFilter& filter = {});

// How many advisories of one code and severity.
struct AdvisoryCount {
  std::string code;
  std::string severity;
  std::int64_t count = 0;
};
// Per (code, severity), sorted by code, then severity (info, warning, alarm, others by name).
std::vector<AdvisoryCount> count_advisories(const std::vector<AdvisoryRow>& advisories);

// Ordered by estimator_id, source_id, epoch, first_seq; empty for a file written before the
// table existed.
std::vector<SkipRow> read_skips(Database& db, const RowFilter& filter = {});

std::int64_t count_samples(Database& db, const RowFilter& filter = {});
std::int64_t count_in_contact_samples(Database& db, const RowFilter& filter = {});
std::int64_t count_estimates(Database& db, const RowFilter& filter = {});
// Samples covered by skip rows (each once: the runs of a restarted estimator may overlap those it
// sent before); 0 before the table existed.
std::int64_t count_skipped_samples(Database& db, const RowFilter& filter = {});
// The same of skip rows in read_skips order, for any store.
std::int64_t covered_samples(const std::vector<SkipRow>& skips);
// Samples the estimators answered: an estimate row each, or a place in a skip row. The one rule
// for "every sample answered" checks.
std::int64_t count_answered(Database& db, const RowFilter& filter = {});

// Distinct source ids of the samples table, sorted.
std::vector<std::string> list_sources(Database& db, const RowFilter& filter = {});
// Distinct streams of the samples table, sorted by source id, then epoch.
std::vector<StreamKey> list_streams(Database& db, const RowFilter& filter = {});

struct EstimatorInfo {
  std::string estimator_id;
  std::string algorithm;
  std::string source_id;
  std::int64_t estimates = 0;
  std::uint64_t epoch = 0;
  std::int64_t skipped_samples = 0;  // answered by skip rows instead of estimates
};
// One entry per (estimator_id, source_id, epoch) in the estimates or estimate_skips table,
// sorted.
std::vector<EstimatorInfo> list_estimators(Database& db, const RowFilter& filter = {});
// The estimators of the estimates table (sorted, as list_estimators) with the samples their skip
// rows cover added, and those with skip rows only added: for any store.
std::vector<EstimatorInfo> with_skips(std::vector<EstimatorInfo> estimators,
                                      const std::vector<SkipRow>& skips);

// One estimate with the sample it answers: what settled-estimate and Table-2 comparisons need.
struct EstimateWithSample {
  EstimateRow estimate;
  double power_setpoint_w = kMissing;  // from the sample (NaN if the sample is missing)
  bool in_contact = false;             // from the sample
  bool has_sample = false;
};
// The estimates of one estimator on one source (one epoch of it, when given), joined with the
// samples of their stream, ordered by epoch, then seq.
std::vector<EstimateWithSample> read_estimate_series(Database& db, const std::string& estimator_id,
                                                     const std::string& source_id,
                                                     std::optional<std::int64_t> run_id = {},
                                                     std::optional<std::uint64_t> epoch = {});

// The estimates skip rows stand for, as the estimator would have sent them one by one: one per
// covered sample, with the run's flags and the h, b, n and sds of the estimate before it (an
// estimator's state does not change while it skips; NaN before its first estimate), innovation
// and NIS 0, and no predicted force, sample time (NaN: the caller has the samples) or cost (0).
// estimates: one estimator's on one stream, ordered by seq; skips: its skip rows of that stream.
// For analyses that look at every answered sample (settled windows, segment counts).
std::vector<EstimateRow> skipped_estimates(const std::vector<EstimateRow>& estimates,
                                           const std::vector<SkipRow>& skips);

// Streams whose last recorded state is silent or lost: cut off, not finished.
std::vector<SourceStatusRow> truncated_sources(Database& db, const RowFilter& filter = {});
// The same, of source_status rows in insertion order (read_source_status), for any store.
std::vector<SourceStatusRow> truncated_sources(std::vector<SourceStatusRow> source_status);
// "stream cut off: the source went lost without FINISHED (514 published by its last status)".
std::string describe_truncation(const SourceStatusRow& last);

// "ok" for a sound file, otherwise SQLite's first complaint.
std::string integrity_check(Database& db);

}  // namespace grindid::store
