// A full disk simulated with PRAGMA max_page_count on the writer's connection: the writer keeps
// its rows, retries with back-off and, once there is room again, commits every row exactly once.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "grindid/store/queries.hpp"
#include "grindid/store/record_writer.hpp"
#include "temp_db.hpp"

namespace grindid::store {
namespace {

using std::chrono::milliseconds;

SampleRow sample(std::uint64_t seq) {
  SampleRow row;
  row.source_id = "sim-1";
  row.seq = seq;
  row.stamp_s = 0.002 * static_cast<double>(seq);
  row.penetration_m = 1.0e-3;
  row.velocity_mps = -0.01;
  row.force_n = 20.0 + static_cast<double>(seq);
  row.in_contact = true;
  return row;
}

std::int64_t scalar(Database& db, const std::string& sql) {
  auto statement = db.prepare(sql);
  EXPECT_TRUE(statement.step());
  return statement.column_int64(0);
}

WriterOptions fault_options(std::size_t batch_rows, std::size_t max_backlog_rows) {
  WriterOptions options;
  options.batch_rows = batch_rows;
  options.batch_interval = std::chrono::hours(1);
  options.max_backlog_rows = max_backlog_rows;
  options.retry_initial = milliseconds(1);
  options.retry_max = milliseconds(4);
  return options;
}

// Caps the file at its current size plus `spare` pages.
void limit_pages(RecordWriter& writer, std::int64_t spare) {
  const auto pages = scalar(writer.database(), "PRAGMA page_count");
  writer.database().exec("PRAGMA max_page_count = " + std::to_string(pages + spare));
}

void lift_page_limit(RecordWriter& writer) {
  writer.database().exec("PRAGMA max_page_count = 1000000000");
}

// Adds rows from `next_seq` until a write has failed; returns the next free seq.
std::uint64_t add_until_full(RecordWriter& writer, std::uint64_t next_seq) {
  while (writer.counters().failed_writes == 0) {
    EXPECT_NO_THROW(writer.add(sample(next_seq)));
    ++next_seq;
    if (next_seq > 1000000) {
      ADD_FAILURE() << "the page limit never filled the disk";
      break;
    }
  }
  return next_seq;
}

struct FaultLog {
  std::vector<StorageFault> faults;
  StorageFaultSink sink() {
    return [this](const StorageFault& f) { faults.push_back(f); };
  }
  std::size_t count(StorageFault::Kind kind) const {
    std::size_t n = 0;
    for (const auto& f : faults) n += f.kind == kind ? 1 : 0;
    return n;
  }
};

TEST(StorageFault, FullDiskRetainsTheRowsAndCommitsEachExactlyOnceWhenSpaceReturns) {
  testing::TempDb temp;
  FaultLog log;
  RecordWriter writer(temp.path(), RunStart{}, fault_options(50, 100000), {}, log.sink());
  limit_pages(writer, 3);
  std::uint64_t next = add_until_full(writer, 0);

  EXPECT_TRUE(writer.failing());
  EXPECT_GT(writer.pending_rows(), 0u);
  ASSERT_GE(log.count(StorageFault::Kind::kWriteFailed), 1u);
  EXPECT_NE(log.faults.front().error.find("full"), std::string::npos) << log.faults.front().error;
  EXPECT_EQ(log.faults.front().retry_in, milliseconds(1));

  // Still full: more rows arrive and are retained, retries keep failing and back off.
  for (int i = 0; i < 500; ++i) {
    EXPECT_NO_THROW(writer.add(sample(next++)));
    if (i % 50 == 0) std::this_thread::sleep_for(milliseconds(2));
  }
  std::this_thread::sleep_for(milliseconds(5));
  EXPECT_FALSE(writer.flush_if_due());
  EXPECT_GE(writer.counters().failed_writes, 2u);
  for (const auto& f : log.faults) {
    if (f.kind == StorageFault::Kind::kWriteFailed) {
      EXPECT_LE(f.retry_in, milliseconds(4));
    }
  }
  EXPECT_EQ(log.faults.back().retry_in, milliseconds(4)) << "back-off grows up to retry_max";
  {
    Database reader(temp.path(), Database::Mode::kReadOnly);
    EXPECT_EQ(count_samples(reader), static_cast<std::int64_t>(writer.counters().samples_stored));
  }
  EXPECT_EQ(writer.counters().samples_stored + writer.pending_rows(), next);
  EXPECT_EQ(writer.counters().rows_dropped(), 0u);

  lift_page_limit(writer);
  std::this_thread::sleep_for(milliseconds(5));
  EXPECT_TRUE(writer.flush_if_due());
  EXPECT_FALSE(writer.failing());
  EXPECT_EQ(writer.pending_rows(), 0u);
  EXPECT_EQ(log.count(StorageFault::Kind::kRecovered), 1u);
  writer.close();

  EXPECT_EQ(writer.counters().samples_stored, next);
  EXPECT_EQ(writer.counters().sample_duplicates, 0u);  // no batch was committed twice
  Database reader(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(count_samples(reader), static_cast<std::int64_t>(next));
  EXPECT_EQ(scalar(reader, "SELECT COUNT(DISTINCT seq) FROM samples"),
            static_cast<std::int64_t>(next));
  EXPECT_EQ(scalar(reader, "SELECT MAX(seq) FROM samples"), static_cast<std::int64_t>(next - 1));
  const auto run = find_run(reader, writer.run_id());
  ASSERT_TRUE(run);
  EXPECT_TRUE(run->ended_utc);
  EXPECT_EQ(run->samples_stored, static_cast<std::int64_t>(next));
}

TEST(StorageFault, RowsBeyondTheBacklogBoundAreDroppedAndCounted) {
  testing::TempDb temp;
  FaultLog log;
  RecordWriter writer(temp.path(), RunStart{}, fault_options(10, 100), {}, log.sink());
  limit_pages(writer, 2);
  std::uint64_t next = add_until_full(writer, 0);
  for (int i = 0; i < 300; ++i) writer.add(sample(next++));

  EXPECT_EQ(writer.pending_rows(), 100u);
  const auto dropped = writer.counters().samples_dropped;
  EXPECT_EQ(writer.counters().samples_stored + writer.pending_rows() + dropped, next);
  EXPECT_GT(dropped, 0u);
  EXPECT_EQ(log.count(StorageFault::Kind::kRowDropped), dropped);
  EXPECT_EQ(log.faults.back().dropped_total, dropped);

  lift_page_limit(writer);
  EXPECT_TRUE(writer.flush());
  writer.close();
  Database reader(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(count_samples(reader), static_cast<std::int64_t>(next - dropped));
  // The retained rows continue what was committed; the refused ones are the newest.
  EXPECT_EQ(scalar(reader, "SELECT MAX(seq) FROM samples"),
            static_cast<std::int64_t>(next - dropped - 1));
}

TEST(StorageFault, CloseWhileStillFullCountsWhatIsLeftAsDropped) {
  testing::TempDb temp;
  FaultLog log;
  std::uint64_t next = 0;
  std::size_t retained = 0;
  std::uint64_t stored = 0;
  {
    RecordWriter writer(temp.path(), RunStart{}, fault_options(20, 1000), {}, log.sink());
    limit_pages(writer, 2);
    next = add_until_full(writer, 0);
    retained = writer.pending_rows();
    EXPECT_NO_THROW(writer.close());
    EXPECT_EQ(writer.counters().samples_dropped, retained);
    EXPECT_EQ(writer.pending_rows(), 0u);
    stored = writer.counters().samples_stored;
    EXPECT_EQ(stored + retained, next);
  }
  EXPECT_GE(log.count(StorageFault::Kind::kRowDropped), 1u);
  Database reader(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(count_samples(reader), static_cast<std::int64_t>(stored));
  EXPECT_EQ(integrity_check(reader), "ok");
}

}  // namespace
}  // namespace grindid::store
