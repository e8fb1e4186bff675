// A run holding two streams of one source (restarted under its id) is reported as two streams.
#include <gtest/gtest.h>

#include "grindid/report/run_data.hpp"
#include "grindid/store/record_writer.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::report {
namespace {

TEST(RunData, TwoEpochsOfOneSourceAreTwoStreamsNamedWithTheirEpoch) {
  test::ScratchDir dir("report-epochs");
  const auto path = dir.file("epochs.db");
  std::int64_t run_id = 0;
  {
    store::RecordWriter writer(path, store::RunStart{});
    run_id = writer.run_id();
    for (const std::uint64_t epoch : {7u, 9u}) {
      for (std::uint64_t seq = 0; seq < 3; ++seq) {
        store::SampleRow s;
        s.source_id = "live-1";
        s.epoch = epoch;
        s.seq = seq;
        s.stamp_s = static_cast<double>(seq);
        writer.add(s);
        store::EstimateRow e;
        e.estimator_id = "ukf";
        e.source_id = "live-1";
        e.epoch = epoch;
        e.seq = seq;
        e.stiffness = static_cast<double>(epoch);
        writer.add(e);
      }
    }
    store::SampleRow other;
    other.source_id = "sim-1";
    other.epoch = 3;
    writer.add(other);
  }
  store::Database db(path, store::Database::Mode::kReadOnly);
  store::SqliteReader reader(db);
  const auto data = load_run(reader, run_id);
  ASSERT_EQ(data.sources.size(), 3u);
  EXPECT_EQ(data.sources[0].name, "live-1 epoch 7");
  EXPECT_EQ(data.sources[1].name, "live-1 epoch 9");
  EXPECT_EQ(data.sources[2].name, "sim-1");  // one stream: its id alone
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& stream = data.sources[i];
    EXPECT_EQ(stream.samples.size(), 3u);
    ASSERT_EQ(stream.estimators.size(), 1u);
    ASSERT_EQ(stream.estimators[0].rows.size(), 3u);
    for (const auto& row : stream.estimators[0].rows) {
      EXPECT_EQ(row.stiffness, static_cast<double>(stream.epoch));  // its own stream's estimates
    }
  }
}

}  // namespace
}  // namespace grindid::report
