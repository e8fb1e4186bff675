#include "storage_alarm.hpp"

#include <gtest/gtest.h>

#include <string>

#include "captured_log.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::logger {
namespace {

TEST(StorageAlarm, RepeatedFaultsAreRateLimitedAndTheRecoveryIsAlwaysLogged) {
  CapturedLog log;
  StorageAlarm alarm(std::chrono::hours(1), 2);
  store::StorageFault failed;
  failed.kind = store::StorageFault::Kind::kWriteFailed;
  failed.error = "test.db: database or disk is full";
  failed.backlog_rows = 123;
  failed.retry_in = std::chrono::milliseconds(400);
  store::StorageFault dropped;
  dropped.kind = store::StorageFault::Kind::kRowDropped;
  dropped.table = "samples";
  for (int i = 0; i < 50; ++i) {
    alarm.on_fault(failed);
    alarm.on_fault(dropped);
  }
  store::StorageFault recovered;
  recovered.kind = store::StorageFault::Kind::kRecovered;
  recovered.outage = std::chrono::milliseconds(2500);
  alarm.on_fault(recovered);

  EXPECT_EQ(log.count("error STORAGE FAULT: test.db: database or disk is full; 123 rows kept in "
                      "memory, retry in 400 ms"),
            2u)
      << log.text();
  EXPECT_EQ(log.count("samples row dropped"), 2u) << log.text();
  EXPECT_EQ(log.count("warning storage recovered after 2.5 s"), 1u) << log.text();
}

TEST(StorageAlarm, AFullDiskUnderTheWriterRaisesItAndTheRecoveryEndsIt) {
  CapturedLog log;
  const grindid::test::ScratchDir dir("logger-alarm");
  StorageAlarm alarm;
  store::WriterOptions options;
  options.batch_rows = 20;
  options.retry_initial = std::chrono::milliseconds(1);
  options.retry_max = std::chrono::milliseconds(1);
  store::RecordWriter writer(dir.file("full.db"), store::RunStart{}, options, {},
                             [&](const store::StorageFault& f) { alarm.on_fault(f); });
  auto pages = writer.database().prepare("PRAGMA page_count");
  ASSERT_TRUE(pages.step());
  writer.database().exec("PRAGMA max_page_count = " + std::to_string(pages.column_int64(0) + 2));
  std::uint64_t seq = 0;
  while (!writer.failing() && seq < 100000) {
    store::SampleRow row;
    row.source_id = "sim-1";
    row.seq = seq++;
    writer.add(row);
  }
  ASSERT_TRUE(writer.failing());
  EXPECT_NE(log.text().find("STORAGE FAULT"), std::string::npos) << log.text();
  EXPECT_NE(log.text().find("full"), std::string::npos) << log.text();
  writer.database().exec("PRAGMA max_page_count = 1000000000");
  EXPECT_TRUE(writer.flush());
  EXPECT_NE(log.text().find("storage recovered"), std::string::npos) << log.text();
  writer.close();
  EXPECT_EQ(writer.counters().samples_stored, seq);
}

}  // namespace
}  // namespace grindid::logger
