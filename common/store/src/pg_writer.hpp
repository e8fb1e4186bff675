// The PostgreSQL StoreWriter: COPY per table (through a staging table and INSERT ... ON CONFLICT
// DO NOTHING for the keyed ones), one transaction per batch, a reconnect before the next batch when
// the server went away. Several recorders (cells, hosts) share one database: each holds an advisory
// lock on its run while it is connected, so a new recorder closes as crashed only the runs nobody
// holds.
#pragma once

#include "grindid/store/store_writer.hpp"
#include "pg_connection.hpp"

namespace grindid::store {

class PgStoreWriter : public StoreWriter {
 public:
  explicit PgStoreWriter(const StoreUri& uri);

  const std::string& location() const override { return db_.location(); }
  std::int64_t close_crashed_runs() override;
  std::int64_t open_run(const RunStart& run) override;
  void write_batch(std::int64_t run_id, const std::deque<StoredRow>& rows, std::size_t count,
                   BatchTally& tally) override;
  void close_run(std::int64_t run_id, const WriterCounters& counters) override;

 private:
  // What a session needs: the staging tables, and the run's lock once the run is open.
  void prepare_session();
  // After a reconnect the staging tables and the lock went with the old session.
  void reconnect_if_lost();
  void lock_run();

  PgConnection db_;
  std::int64_t run_id_ = 0;  // 0 until open_run
};

}  // namespace grindid::store
