// Writes recorded rows into the database in batched transactions with prepared statements.
// One run row per writer: opened by the constructor, closed (ended_utc, counts) by close().
// Not thread-safe: the owner calls it from one thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "grindid/store/database.hpp"
#include "grindid/store/rows.hpp"

namespace grindid::store {

struct WriterOptions {
  // A transaction is committed once this many rows are pending ...
  std::size_t batch_rows = 2000;
  // ... or the oldest pending row is this old (checked by add() and flush_if_due()).
  std::chrono::milliseconds batch_interval{250};
};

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
  std::uint64_t sample_duplicates = 0;
  std::uint64_t estimate_duplicates = 0;
  std::uint64_t truth_duplicates = 0;
  std::uint64_t transactions = 0;  // commits so far

  std::uint64_t rows_stored() const {
    return samples_stored + estimates_stored + status_stored + truth_stored;
  }
  std::uint64_t duplicates() const {
    return sample_duplicates + estimate_duplicates + truth_duplicates;
  }
};

// An INSERT OR IGNORE that hit an existing unique key. table: "samples", "estimates" or "truth";
// key: e.g. "source_id=sim-1 seq=42"; total: duplicates so far (all tables).
struct Duplicate {
  std::string table;
  std::string key;
  std::uint64_t total = 0;
};
using DuplicateSink = std::function<void(const Duplicate&)>;

class RecordWriter {
 public:
  // Opens (creating if needed) the database, sets up the schema and opens a run row.
  RecordWriter(const std::string& path, const RunStart& run, WriterOptions options = {},
               DuplicateSink on_duplicate = {});
  // Closes the run if close() was not called; never throws.
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  void add(const SampleRow& row);
  void add(const EstimateRow& row);
  void add(const StatusRow& row);
  void add(const TruthRow& row);

  // Commits when a batch is full or old enough; returns true if it committed.
  bool flush_if_due();
  // Commits whatever is pending.
  void flush();
  // Commits, then writes ended_utc and the counts into the run row. Idempotent.
  void close();

  std::int64_t run_id() const { return run_id_; }
  const WriterCounters& counters() const { return counters_; }
  std::size_t pending_rows() const { return pending_; }
  const std::string& path() const { return db_.path(); }

 private:
  void before_insert();
  void after_insert(bool inserted, const char* table, const std::string& key, std::uint64_t& stored,
                    std::uint64_t& duplicates);
  void commit();

  Database db_;
  WriterOptions options_;
  DuplicateSink on_duplicate_;
  Statement insert_sample_;
  Statement insert_estimate_;
  Statement insert_status_;
  Statement insert_truth_;
  std::int64_t run_id_ = 0;
  WriterCounters counters_;
  std::size_t pending_ = 0;
  bool in_transaction_ = false;
  bool closed_ = false;
  std::chrono::steady_clock::time_point batch_started_;
};

}  // namespace grindid::store
