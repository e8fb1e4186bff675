// The SQLite StoreWriter: one file, prepared INSERT OR IGNORE statements, WAL.
#pragma once

#include "grindid/store/store_writer.hpp"

namespace grindid::store {

class SqliteStoreWriter : public StoreWriter {
 public:
  explicit SqliteStoreWriter(const std::string& path);

  const std::string& location() const override { return db_.path(); }
  std::int64_t close_crashed_runs() override;
  std::int64_t open_run(const RunStart& run) override;
  void write_batch(std::int64_t run_id, const std::deque<StoredRow>& rows, std::size_t count,
                   BatchTally& tally) override;
  void close_run(std::int64_t run_id, const WriterCounters& counters) override;
  Database* sqlite_database() override { return &db_; }

 private:
  bool insert(std::int64_t run_id, const SampleRow& row);
  bool insert(std::int64_t run_id, const EstimateRow& row);
  bool insert(std::int64_t run_id, const StatusRow& row);
  bool insert(std::int64_t run_id, const TruthRow& row);
  bool insert(std::int64_t run_id, const SourceStatusRow& row);
  bool insert(std::int64_t run_id, const AdvisoryRow& row);
  bool insert(std::int64_t run_id, const SkipRow& row);
  void abandon_transaction();

  Database db_;
  Statement insert_sample_;
  Statement insert_estimate_;
  Statement insert_status_;
  Statement insert_truth_;
  Statement insert_source_status_;
  Statement insert_advisory_;
  Statement insert_skip_;
};

}  // namespace grindid::store
