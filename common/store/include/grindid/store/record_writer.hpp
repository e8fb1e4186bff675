// Writes recorded rows into the database in batched transactions with prepared statements.
// One run row per writer: opened by the constructor, closed (ended_utc, counts, end_state
// "stopped") by close(). A run a killed recorder left open is closed as "crashed" by the next
// writer that opens the file.
// Not thread-safe: the owner calls it from one thread.
//
// Rows are kept in memory until their transaction has committed. When a commit (or an insert)
// fails with a transient error (disk full, I/O error, busy: StoreError::transient()), the
// transaction is rolled back, the rows stay in memory and the write is retried with a growing
// back-off; once the disk has room again every retained row is committed, exactly once. While the
// store is failing, at most max_backlog_rows rows are retained: further rows are refused and
// counted as dropped per table (the rows already retained are kept, so what reaches the file is
// an unbroken continuation of what was committed before the fault, followed by one counted gap).
// Every failed attempt, every dropped row and the recovery are reported to the StorageFaultSink.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "grindid/store/database.hpp"
#include "grindid/store/rows.hpp"
#include "grindid/store/store_writer.hpp"

namespace grindid::store {

struct WriterOptions {
  // A transaction is committed once this many rows are pending ...
  std::size_t batch_rows = 2000;
  // ... or the oldest pending row is this old (checked by add() and flush_if_due()).
  std::chrono::milliseconds batch_interval{250};
  // Rows retained in memory while the store fails (a full disk): beyond this many, new rows are
  // dropped and counted. About 300 bytes per row: the default is a few hundred MB at most, over a
  // minute of a busy cell.
  std::size_t max_backlog_rows = 500000;
  // Back-off between retries of a failed write: starts here, doubles per failure ...
  std::chrono::milliseconds retry_initial{100};
  // ... up to this.
  std::chrono::milliseconds retry_max{5000};
};

// An INSERT OR IGNORE that hit an existing unique key. table: "samples", "estimates", "truth",
// "advisories" or "estimate_skips"; key: e.g. "source_id=sim-1 seq=42"; total: duplicates so far
// (all tables).
struct Duplicate {
  std::string table;
  std::string key;
  std::uint64_t total = 0;
};
using DuplicateSink = std::function<void(const Duplicate&)>;

// A storage fault as the owner should hear of it (the writer itself does not log).
struct StorageFault {
  enum class Kind {
    kWriteFailed,  // a transaction was rolled back; its rows are retained for a retry
    kRowDropped,   // a row was refused (backlog full) or left uncommitted at close()
    kRecovered,    // the retained backlog is committed; writing is back to normal
  };
  Kind kind = Kind::kWriteFailed;
  std::string error;                // SQLite's message (kWriteFailed, and kRowDropped at close)
  std::string table;                // kRowDropped: the table of the refused row
  std::size_t backlog_rows = 0;     // rows retained in memory now
  std::uint64_t failed_writes = 0;  // failed attempts so far (all faults)
  std::uint64_t dropped_total = 0;  // rows dropped so far (all tables)
  std::chrono::milliseconds retry_in{0};  // kWriteFailed: the next attempt is this far away
  std::chrono::milliseconds outage{0};    // kRecovered: how long the store was failing
};
using StorageFaultSink = std::function<void(const StorageFault&)>;

class RecordWriter {
 public:
  // Opens (creating if needed) the database, sets up the schema and opens a run row.
  // store: a store URI (parse_store_uri): an SQLite file or a PostgreSQL database.
  RecordWriter(const std::string& store, const RunStart& run, WriterOptions options = {},
               DuplicateSink on_duplicate = {}, StorageFaultSink on_fault = {});
  // Closes the run if close() was not called; never throws.
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  void add(const SampleRow& row);
  void add(const EstimateRow& row);
  void add(const StatusRow& row);
  void add(const TruthRow& row);
  void add(const SourceStatusRow& row);
  void add(const AdvisoryRow& row);
  void add(const SkipRow& row);

  // Commits when a batch is full or old enough (while failing: when the back-off has passed);
  // returns true if everything pending was committed.
  bool flush_if_due();
  // Tries to commit whatever is pending now, back-off or not; returns true if nothing is left
  // pending. A transient failure keeps the rows (see above); any other error throws StoreError.
  bool flush();
  // Commits, then writes ended_utc and the counts into the run row. Idempotent. Rows that still
  // cannot be committed (the disk is still full) are counted as dropped and reported; if the run
  // row cannot be updated either, the run stays open in the file (like a killed recorder).
  void close();

  std::int64_t run_id() const { return run_id_; }
  // Runs left open by a recorder that died, closed as crashed when this writer opened the file.
  std::int64_t crashed_runs_closed() const { return crashed_runs_closed_; }
  const WriterCounters& counters() const { return counters_; }
  std::size_t pending_rows() const { return pending_.size(); }
  // Whether the last write failed (rows are being retained for a retry).
  bool failing() const { return failing_; }
  // The store as logs may show it (a file path, or a PostgreSQL URI without a password).
  const std::string& path() const { return store_->location(); }
  // The SQLite connection, for per-connection settings (e.g. PRAGMA max_page_count as a quota);
  // throws StoreError for another store.
  Database& database();

 private:
  using Row = StoredRow;

  void enqueue(Row row, const char* table, std::uint64_t& dropped);
  bool write_pending();
  void write_batch(std::size_t rows);
  void on_write_failed(const StoreError& error);
  void report(StorageFault fault) const;

  std::unique_ptr<StoreWriter> store_;
  WriterOptions options_;
  DuplicateSink on_duplicate_;
  StorageFaultSink on_fault_;
  std::int64_t crashed_runs_closed_ = 0;
  std::int64_t run_id_ = 0;
  WriterCounters counters_;
  std::deque<Row> pending_;  // in arrival order, not yet committed
  bool closed_ = false;
  std::chrono::steady_clock::time_point batch_started_;  // when the oldest pending row came
  // The fault state: set by a failed write, cleared when the backlog is committed.
  bool failing_ = false;
  std::chrono::steady_clock::time_point failing_since_;
  std::chrono::steady_clock::time_point next_retry_;
  std::chrono::milliseconds retry_delay_{0};
};

}  // namespace grindid::store
