// The storage interface under RecordWriter: one implementation per store (SQLite, PostgreSQL),
// each with its own SQL. RecordWriter keeps the batching, the backlog and the retries; a
// StoreWriter only commits one batch at a time, all of it or nothing, and keeps the run row.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "grindid/store/database.hpp"
#include "grindid/store/rows.hpp"
#include "grindid/store/store_uri.hpp"

namespace grindid::store {

// What the run row records about the recorder.
struct RunStart {
  std::optional<int> domain_id;
  std::string host;           // empty: the writer asks the system
  std::string logger_config;  // e.g. the config file name and its text
};

struct WriterCounters {
  std::uint64_t samples_stored = 0;
  std::uint64_t estimates_stored = 0;
  std::uint64_t status_stored = 0;
  std::uint64_t truth_stored = 0;
  std::uint64_t source_status_stored = 0;
  std::uint64_t advisories_stored = 0;
  std::uint64_t skips_stored = 0;  // skip rows, not the samples they cover
  std::uint64_t sample_duplicates = 0;
  std::uint64_t estimate_duplicates = 0;
  std::uint64_t truth_duplicates = 0;
  std::uint64_t advisory_duplicates = 0;
  std::uint64_t skip_duplicates = 0;
  std::uint64_t transactions = 0;  // commits so far
  // Rows refused because the backlog was full while the store was failing, or still uncommitted
  // when the run was closed.
  std::uint64_t samples_dropped = 0;
  std::uint64_t estimates_dropped = 0;
  std::uint64_t status_dropped = 0;
  std::uint64_t truth_dropped = 0;
  std::uint64_t source_status_dropped = 0;
  std::uint64_t advisories_dropped = 0;
  std::uint64_t skips_dropped = 0;
  std::uint64_t failed_writes = 0;  // transactions rolled back by a transient error

  std::uint64_t rows_stored() const {
    return samples_stored + estimates_stored + status_stored + truth_stored + source_status_stored +
           advisories_stored + skips_stored;
  }
  std::uint64_t rows_dropped() const {
    return samples_dropped + estimates_dropped + status_dropped + truth_dropped +
           source_status_dropped + advisories_dropped + skips_dropped;
  }
  std::uint64_t duplicates() const {
    return sample_duplicates + estimate_duplicates + truth_duplicates + advisory_duplicates +
           skip_duplicates;
  }
};

using StoredRow = std::variant<SampleRow, EstimateRow, StatusRow, TruthRow, SourceStatusRow,
                               AdvisoryRow, SkipRow>;

// What one batch did, applied to the counters only once its transaction has committed (a rolled
// back batch is written again later and must not be counted twice).
struct BatchTally {
  WriterCounters counted;
  std::vector<std::pair<const char*, std::string>> duplicates;  // table, key

  // Counts a row as stored, or as a duplicate of a row already in the store (keyed rows only).
  void count(const SampleRow& row, bool inserted);
  void count(const EstimateRow& row, bool inserted);
  void count(const StatusRow& row, bool inserted);
  void count(const TruthRow& row, bool inserted);
  void count(const SourceStatusRow& row, bool inserted);
  void count(const AdvisoryRow& row, bool inserted);
  void count(const SkipRow& row, bool inserted);
};

class StoreWriter {
 public:
  virtual ~StoreWriter() = default;

  // The store as logs may show it (StoreUri::display).
  virtual const std::string& location() const = 0;
  // Closes the runs whose recorder died (see RecordWriter) as crashed; returns how many.
  virtual std::int64_t close_crashed_runs() = 0;
  // Inserts this recorder's run row; returns its run_id.
  virtual std::int64_t open_run(const RunStart& run) = 0;
  // Inserts rows[0, count) under run_id in one transaction, tallying each row. Throws StoreError
  // (transient() when a retry may succeed); then nothing of the batch is in the store.
  virtual void write_batch(std::int64_t run_id, const std::deque<StoredRow>& rows,
                           std::size_t count, BatchTally& tally) = 0;
  // Writes ended_utc, the counts and end_state "stopped" into the run row, and settles the
  // store (SQLite folds its WAL back into the file). Throws StoreError.
  virtual void close_run(std::int64_t run_id, const WriterCounters& counters) = 0;
  // The SQLite connection, or nullptr for another store.
  virtual Database* sqlite_database() { return nullptr; }
};

// Opens the store a URI names (creating the file or the tables when missing, migrating older
// ones) for recording. Throws StoreError with a clear message for a bad URI, an unreachable server
// or refused credentials.
std::unique_ptr<StoreWriter> open_store_writer(const std::string& uri);

}  // namespace grindid::store
