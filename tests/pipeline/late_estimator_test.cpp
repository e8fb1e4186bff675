// (d) An estimator started while the stream runs joins it and, the samples being TRANSIENT_LOCAL
// with the last 60 s kept, first answers what was published before it joined, from seq 0: it
// ends with an estimate for every sample and finishes with the others.
#include <csignal>
#include <thread>

#include "db_checks.hpp"
#include "grindid/store/queries.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

TEST_F(PipelineTest, ASecondEstimatorStartedMidRunJoinsAndPublishes) {
  constexpr int kDomain = 63;
  const auto db_path = scratch("late.db");
  const auto expected = short_sim_samples();
  auto& logger = start_logger(kDomain, db_path);
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml");
  // Half real time: the ~9 s stream leaves room to join in the middle, even on a busy machine.
  auto& acquisition = start_sim(kDomain, 2, "0.5");
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 1, 30s)) << "the stream did not start";
  std::this_thread::sleep_for(1000ms);
  ASSERT_TRUE(acquisition.running()) << "the stream ended before the late estimator started";
  auto& rls = start_estimator(kDomain, "estimator_rls.yaml");

  ASSERT_EQ(acquisition.wait_or_kill(60s), 0);
  ASSERT_EQ(ukf.wait_or_kill(30s), 0);
  ASSERT_EQ(rls.wait_or_kill(30s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  EXPECT_EQ(answered_seqs(db, "ukf", "sim-7").size(), expected);
  const auto late = answered_seqs(db, "rls", "sim-7");
  ASSERT_FALSE(late.empty()) << "the late estimator published nothing";
  EXPECT_EQ(late.front(), 0u);  // it joined after the start, but the history had seq 0 ...
  EXPECT_EQ(late.size(), expected);
  EXPECT_EQ(late.back(), expected - 1);  // ... and it answered up to the last sample
  EXPECT_TRUE(contiguous(late));
  const auto status = last_status(db, "rls");
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->finished);
  EXPECT_EQ(status->samples_received, late.size());
}

}  // namespace
}  // namespace grindid::pipeline_test
