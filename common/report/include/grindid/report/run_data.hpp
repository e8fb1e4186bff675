// Everything the report needs from one recorded run, loaded once from the database.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grindid/store/rows.hpp"
#include "grindid/store/store_reader.hpp"

namespace grindid::report {

// The answers of one estimator to one source, ordered by seq: its estimates and, for the samples
// it skipped as runs (estimate_skips), the estimates they stand for (store::skipped_estimates).
struct EstimatorSeries {
  std::string estimator_id;
  std::string algorithm;
  std::vector<store::EstimateRow> rows;
  // Of rows, those that stand for samples skipped as runs rather than recorded estimates.
  std::uint64_t skipped_as_runs = 0;
};

// One acquisition stream of a run, (source_id, epoch), with everything that answered it.
struct SourceData {
  std::string source_id;
  std::uint64_t epoch = 0;
  // What the report calls it: the source id, with the epoch when the run holds several streams
  // of that source ("sim-7 epoch 1766250000123456").
  std::string name;
  std::vector<store::SampleRow> samples;    // ordered by seq
  std::vector<EstimatorSeries> estimators;  // ordered by estimator_id
  std::vector<store::TruthRow> truth;       // ordered by seq_begin; empty unless simulated
  // Set when its recorded status history ends silent or lost (store::describe_truncation).
  std::string cut_off;
};

struct RunData {
  store::RunRow run;
  std::vector<SourceData> sources;       // ordered by source_id, then epoch
  std::vector<store::StatusRow> status;  // as received
  // grindid-advisor's advisories of the run, by sample time (none before the logger stored them).
  std::vector<store::AdvisoryRow> advisories;
};

// Loads a run from any store; throws std::runtime_error when the run does not exist.
RunData load_run(store::StoreReader& db, std::int64_t run_id);

// Run ids present in the database, ascending.
std::vector<std::int64_t> run_ids(store::StoreReader& db);

}  // namespace grindid::report
