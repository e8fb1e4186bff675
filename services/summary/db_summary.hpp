// Reads a recorded database and builds, per stream (source_id, epoch), the settled-estimate table
// of every estimator next to the simulator's truth (Table-2 style).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grindid/analysis/settled_table.hpp"
#include "grindid/store/store_reader.hpp"

namespace grindid::summary {

struct SourceSummary {
  std::string source_id;
  std::uint64_t epoch = 0;
  // The source id, with the epoch when the database holds several streams of the source.
  std::string name;
  std::int64_t samples = 0;
  std::int64_t in_contact_samples = 0;
  struct Estimator {
    std::string name;  // "id (algorithm)"
    std::int64_t estimates = 0;
    std::int64_t skipped_as_runs = 0;  // samples answered by skip rows instead
  };
  std::vector<Estimator> estimators;
  analysis::SettledTable table;
  // Set when the source's recorded status history ends silent or lost: the stream was cut off
  // (the source died), not finished.
  std::optional<std::string> cut_off;
};

struct SummaryOptions {
  std::optional<std::int64_t> run_id;  // empty: every run (a source may span runs)
  std::optional<std::string> source_id;
  double settled_fraction = analysis::kDefaultSettledFraction;
};

std::vector<SourceSummary> summarize(store::StoreReader& db, const SummaryOptions& options);

// The printed form: a header per stream, then the table.
std::string format_summary(const std::vector<SourceSummary>& summaries);

// The advisories of the runs and source the options select, by sample time.
std::vector<store::AdvisoryRow> read_advisories(store::StoreReader& db,
                                                const SummaryOptions& options);

// "no advisories", or "advisories:" and one line per code with its count (and severities).
std::string format_advisories(const std::vector<store::AdvisoryRow>& advisories);

// "source S: stream cut off: ..." for every source whose stream was cut off.
std::vector<std::string> cut_off_streams(const std::vector<SourceSummary>& summaries);

// "source S, estimator segment N: incomplete (...)" for every segment without a settled value.
std::vector<std::string> segments_without_settled_value(
    const std::vector<SourceSummary>& summaries);

}  // namespace grindid::summary
