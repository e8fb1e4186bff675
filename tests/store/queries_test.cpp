#include "grindid/store/queries.hpp"

#include <gtest/gtest.h>

#include "grindid/store/record_writer.hpp"
#include "temp_db.hpp"

namespace grindid::store {
namespace {

class Queries : public ::testing::Test {
 protected:
  void SetUp() override {
    RecordWriter writer(temp_.path(), RunStart{});
    run_ = writer.run_id();
    for (std::uint64_t seq = 0; seq < 20; ++seq) {
      SampleRow s;
      s.source_id = "sim-1";
      s.seq = seq;
      s.power_setpoint_w = seq < 10 ? 500.0 : 1500.0;
      s.in_contact = seq >= 5;
      writer.add(s);
      // rls answers only every second sample, so the join has to line seq up.
      for (const char* id : {"ukf-1", "rls-1"}) {
        if (std::string(id) == "rls-1" && seq % 2 == 1) continue;
        EstimateRow e;
        e.estimator_id = id;
        e.algorithm = std::string(id).substr(0, 3);
        e.source_id = "sim-1";
        e.seq = seq;
        e.stiffness = static_cast<double>(seq);
        writer.add(e);
      }
    }
    EstimateRow orphan;  // an estimate whose sample was never recorded
    orphan.estimator_id = "ukf-1";
    orphan.source_id = "sim-1";
    orphan.seq = 99;
    writer.add(orphan);
    TruthRow truth;
    truth.source_id = "sim-1";
    truth.seq_begin = 5;
    truth.stiffness = 1.64e4;
    writer.add(truth);
  }

  testing::TempDb temp_;
  std::int64_t run_ = 0;
};

TEST_F(Queries, CountsSamplesAndContact) {
  Database db(temp_.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(count_samples(db), 20);
  EXPECT_EQ(count_in_contact_samples(db), 15);
  EXPECT_EQ(count_in_contact_samples(db, RowFilter{run_, "sim-1", {}, {}}), 15);
  EXPECT_EQ(count_in_contact_samples(db, RowFilter{run_ + 1, {}, {}, {}}), 0);
  EXPECT_EQ(count_samples(db, RowFilter{{}, "other", {}, {}}), 0);
  EXPECT_EQ(list_sources(db), std::vector<std::string>{"sim-1"});
}

TEST_F(Queries, ListsEstimators) {
  Database db(temp_.path(), Database::Mode::kReadOnly);
  const auto estimators = list_estimators(db);
  ASSERT_EQ(estimators.size(), 2u);
  EXPECT_EQ(estimators[0].estimator_id, "rls-1");
  EXPECT_EQ(estimators[0].estimates, 10);
  EXPECT_EQ(estimators[1].estimator_id, "ukf-1");
  EXPECT_EQ(estimators[1].algorithm, "ukf");
  EXPECT_EQ(estimators[1].estimates, 21);
  EXPECT_EQ(count_estimates(db, RowFilter{{}, {}, "rls-1", {}}), 10);
}

TEST_F(Queries, ReadsEstimatesInOrderAndFiltered) {
  Database db(temp_.path(), Database::Mode::kReadOnly);
  const auto rls = read_estimates(db, RowFilter{{}, {}, "rls-1", {}});
  ASSERT_EQ(rls.size(), 10u);
  for (std::size_t i = 0; i < rls.size(); ++i) EXPECT_EQ(rls[i].seq, 2 * i);
  EXPECT_EQ(read_estimates(db).size(), 31u);
}

TEST_F(Queries, JoinsEstimatesWithTheirSamples) {
  Database db(temp_.path(), Database::Mode::kReadOnly);
  const auto series = read_estimate_series(db, "ukf-1", "sim-1", run_);
  ASSERT_EQ(series.size(), 21u);
  EXPECT_EQ(series[4].estimate.seq, 4u);
  EXPECT_FALSE(series[4].in_contact);
  EXPECT_TRUE(series[5].in_contact);
  EXPECT_EQ(series[12].power_setpoint_w, 1500.0);
  EXPECT_TRUE(series[12].has_sample);
  EXPECT_FALSE(series[20].has_sample);  // seq 99
  EXPECT_TRUE(read_estimate_series(db, "nobody", "sim-1").empty());
}

TEST_F(Queries, ReadsTruthAndRuns) {
  Database db(temp_.path(), Database::Mode::kReadOnly);
  const auto truth = read_truth(db);
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_EQ(truth[0].seq_begin, 5u);
  EXPECT_EQ(truth[0].stiffness, 1.64e4);
  const auto runs = list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].run_id, run_);
  EXPECT_EQ(runs[0].samples_stored, 20);
  EXPECT_EQ(integrity_check(db), "ok");
}

}  // namespace
}  // namespace grindid::store

namespace grindid::store {
namespace {

// A database recorded before the status carried `reopened`, opened read-only (a report does
// not add columns): the rows read with no reopened count rather than 0 or an error.
TEST(QueriesOfOldFiles, StatusWithoutReopenedReadsAsNone) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    db.exec(
        "CREATE TABLE status(run_id INTEGER NOT NULL, received_utc TEXT, estimator_id TEXT, "
        "algorithm TEXT, updates INTEGER, skipped INTEGER, rejected INTEGER, repaired INTEGER, "
        "samples_received INTEGER, config_summary TEXT, finished INTEGER)");
    db.exec("INSERT INTO status VALUES(1, 'utc', 'rls-1', 'rls', 9, 1, 2, 3, 15, 'rls', 1)");
  }
  Database db(temp.path(), Database::Mode::kReadOnly);
  const auto rows = read_status(db);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].estimator_id, "rls-1");
  EXPECT_EQ(rows[0].repaired, 3u);
  EXPECT_EQ(rows[0].samples_received, 15u);
  EXPECT_FALSE(rows[0].reopened);
}

// A source restarted under its id: two epochs with the same seqs, told apart everywhere.
TEST(QueriesOfStreams, EstimatesJoinTheSamplesOfTheirOwnEpoch) {
  testing::TempDb temp;
  {
    RecordWriter writer(temp.path(), RunStart{});
    for (const std::uint64_t epoch : {1000u, 2000u}) {
      for (std::uint64_t seq = 0; seq < 4; ++seq) {
        SampleRow s;
        s.source_id = "live-1";
        s.epoch = epoch;
        s.seq = seq;
        s.power_setpoint_w = epoch == 1000 ? 500.0 : 1500.0;
        s.in_contact = epoch == 2000;
        writer.add(s);
        EstimateRow e;
        e.estimator_id = "ukf-1";
        e.source_id = "live-1";
        e.epoch = epoch;
        e.seq = seq;
        writer.add(e);
      }
      SourceStatusRow status;
      status.source_id = "live-1";
      status.epoch = epoch;
      status.state = epoch == 1000 ? "lost" : "finished";
      status.origin = "status";
      status.queue_overflows = 3;
      writer.add(status);
    }
    writer.close();
    EXPECT_EQ(writer.counters().samples_stored, 8u);  // no duplicates across epochs
  }
  Database db(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(list_streams(db), (std::vector<StreamKey>{{"live-1", 1000}, {"live-1", 2000}}));
  EXPECT_EQ(list_sources(db), std::vector<std::string>{"live-1"});
  RowFilter second;
  second.epoch = 2000;
  EXPECT_EQ(count_samples(db, second), 4);
  EXPECT_EQ(count_in_contact_samples(db, second), 4);
  const auto estimators = list_estimators(db);
  ASSERT_EQ(estimators.size(), 2u);  // one per stream
  EXPECT_EQ(estimators[0].epoch, 1000u);
  EXPECT_EQ(estimators[1].estimates, 4);
  const auto series = read_estimate_series(db, "ukf-1", "live-1", {}, 2000);
  ASSERT_EQ(series.size(), 4u);
  for (const auto& point : series) {
    EXPECT_EQ(point.estimate.epoch, 2000u);
    EXPECT_EQ(point.power_setpoint_w, 1500.0);  // the second epoch's sample, not the first's
    EXPECT_TRUE(point.in_contact);
  }
  EXPECT_EQ(read_estimate_series(db, "ukf-1", "live-1").size(), 8u);
  // The first stream was cut off, the second finished: only the first is truncated.
  const auto truncated = truncated_sources(db);
  ASSERT_EQ(truncated.size(), 1u);
  EXPECT_EQ(truncated[0].epoch, 1000u);
  EXPECT_EQ(read_source_status(db).at(1).queue_overflows, 3u);
}

}  // namespace
}  // namespace grindid::store
