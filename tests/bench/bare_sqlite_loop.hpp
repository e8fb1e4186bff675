// The reference the logger's store is measured against: the recording schema (create_schema:
// WAL, synchronous=NORMAL), prepared INSERT OR IGNORE statements bound with SQLITE_STATIC, one
// transaction per second, nothing else: no queue, no retry, no counting, no clock per row.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "grindid/store/rows.hpp"

namespace grindid::bench {

// The rows of one seq: its sample and the estimates of two estimators.
struct SeqRows {
  store::SampleRow sample;
  store::EstimateRow first;
  store::EstimateRow second;
};
using SeqRowsOf = std::function<SeqRows(std::uint64_t seq)>;

// Inserts at least `rows` rows (whole seqs) into a new SQLite file at path; rows per second,
// from opening the file to the last commit (StoreError on failure).
double bare_sqlite_rows_per_second(const std::string& path, std::uint64_t rows,
                                   const SeqRowsOf& rows_of);

}  // namespace grindid::bench
