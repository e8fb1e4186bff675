// (e) Stopping the logger mid-run: SIGTERM leaves a consistent, closed database holding exactly
// what the logger reported; even SIGKILL keeps every committed batch readable.
#include <csignal>
#include <thread>

#include "db_checks.hpp"
#include "grindid/store/queries.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

TEST_F(PipelineTest, SigtermToTheLoggerMidRunLeavesAConsistentDatabase) {
  constexpr int kDomain = 64;
  const auto db_path = scratch("sigterm.db");
  const auto expected = short_sim_samples();
  auto& logger = start_logger(kDomain, db_path);
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml");
  // Half real time (~9 s): the stop surely comes mid-stream.
  auto& acquisition = start_sim(kDomain, 2, "0.5");
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 200, 30s)) << "no data recorded";
  ASSERT_TRUE(acquisition.running());
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);
  EXPECT_TRUE(acquisition.running()) << "too late: the stream had ended";
  EXPECT_TRUE(ukf.running());  // the others go on without the logger
  acquisition.send(SIGTERM);
  ukf.send(SIGTERM);
  acquisition.wait_or_kill(30s);
  ukf.wait_or_kill(30s);

  const auto final_counts = parse_final_counts(logger.log());
  ASSERT_GT(final_counts.samples, 0) << logger.log();
  store::Database db(db_path, store::Database::Mode::kReadOnly);
  EXPECT_EQ(store::integrity_check(db), "ok");
  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_TRUE(runs[0].ended_utc);
  EXPECT_EQ(runs[0].samples_stored, final_counts.samples);
  EXPECT_EQ(runs[0].estimates_stored, final_counts.estimates);
  EXPECT_EQ(store::count_samples(db), final_counts.samples);
  EXPECT_EQ(store::count_estimates(db), final_counts.estimates);
  const auto seqs = sample_seqs(db, "sim-7");
  EXPECT_LT(seqs.size(), expected);  // stopped mid-run
  EXPECT_EQ(seqs.front(), 0u);
  EXPECT_TRUE(contiguous(seqs));  // no gap in what it recorded
}

TEST_F(PipelineTest, SigkillToTheLoggerKeepsTheCommittedBatches) {
  constexpr int kDomain = 65;
  const auto db_path = scratch("sigkill.db");
  auto& logger = start_logger(kDomain, db_path);
  auto& acquisition = start_sim(kDomain, 1, "1");
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 200, 30s)) << "no data recorded";
  logger.send(SIGKILL);
  EXPECT_EQ(logger.wait_or_kill(10s), 128 + SIGKILL);
  // The acquisition would wait for the dead reader's acknowledgements: not what is tested here.
  acquisition.send(SIGKILL);
  acquisition.wait_or_kill(10s);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  EXPECT_EQ(store::integrity_check(db), "ok");
  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_FALSE(runs[0].ended_utc);  // never closed: the report can tell
  const auto seqs = sample_seqs(db, "sim-7");
  ASSERT_FALSE(seqs.empty());
  EXPECT_EQ(seqs.front(), 0u);
  EXPECT_TRUE(contiguous(seqs));
}

}  // namespace
}  // namespace grindid::pipeline_test
