// The logger killed with SIGKILL in the middle of a real-time run and restarted 5 s later on the
// same database: the samples' durable history and the estimates' give the new logger what the
// dead one missed, so the file ends with every sample and every estimate exactly once, the dead
// logger's run marked crashed and the new one's closed; the acquisition ends by itself and every
// process left exits within 2 s of SIGTERM.
#include <csignal>
#include <iostream>
#include <thread>

#include "grindid/store/queries.hpp"
#include "grindid/store/rows.hpp"
#include "kill_restart_fixture.hpp"
#include "stop_timing.hpp"

namespace grindid::faults_test {
namespace {

using namespace std::chrono_literals;

class LoggerKilledAndRestarted : public KillRestartTest {};

TEST_P(LoggerKilledAndRestarted, StoresEverySampleAndEstimateOnceAndMarksTheRunCrashed) {
  const int domain = GetParam().domain;
  const auto config = faults_config("realtime_sim.yaml");
  const auto expected = simulated_samples(config);
  const std::string source = "sim-11";
  const auto db_path = scratch("restart.db");
  // 1.5 to 4 s into the ~11 s stream, so the restart 5 s later still meets it running.
  const auto kill_after = kill_moment(1500ms, 4000ms);

  auto* logger = &start_logger(domain, db_path);
  // Without --exit-when-finished: it is stopped with SIGTERM at the end, and timed.
  auto& rls = start_estimator(domain, "estimator_rls.yaml", {});
  auto& acquisition = start_sim(domain, 2, "1", config);
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 1, 30s)) << "the stream did not start";
  std::this_thread::sleep_for(kill_after);
  ASSERT_TRUE(acquisition.running()) << "the stream ended before the kill";
  kill(*logger);
  std::this_thread::sleep_for(5s);
  const bool stream_still_running = acquisition.running();
  logger = &start("logger-restarted", "grindid-logger",
                  {"--config", test_config("logger_fast.yaml"), "--db", db_path}, domain);

  // The acquisition ends by itself: the stream (~11 s), then at most its ack_timeout_s (2 s)
  // for the dead logger's acknowledgements.
  EXPECT_EQ(acquisition.wait_or_kill(40s), 0);
  EXPECT_TRUE(wait_for_recorded(db_path, static_cast<std::int64_t>(expected),
                                static_cast<std::int64_t>(expected), 30s))
      << "the restarted logger did not receive every sample and estimate";

  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(rls, SIGTERM))) << "the estimator";
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(*logger, SIGTERM))) << "the restarted logger";

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  expect_every_sample_stored_and_answered(db, source, expected, {"rls"});

  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].end_state, std::string(store::kRunCrashed));
  EXPECT_FALSE(runs[0].ended_utc);
  EXPECT_GT(runs[0].samples_stored.value_or(0), 0);
  EXPECT_EQ(runs[1].end_state, std::string(store::kRunStopped));
  EXPECT_TRUE(runs[1].ended_utc);
  // Together the two runs stored each sample once; the new one ignored what the first had.
  EXPECT_EQ(runs[0].samples_stored.value_or(0) + runs[1].samples_stored.value_or(0),
            static_cast<std::int64_t>(expected));
  EXPECT_NE(logger->log().find("marked crashed"), std::string::npos);
  std::cout << "kill after " << kill_after.count() << " ms; stream "
            << (stream_still_running ? "still running" : "already ended")
            << " at the restart; first run stored " << runs[0].samples_stored.value_or(0)
            << " samples, the restarted one " << runs[1].samples_stored.value_or(0) << "\n";
}

INSTANTIATE_TEST_SUITE_P(ThreeKillMoments, LoggerKilledAndRestarted,
                         ::testing::Values(KillCase{170, 7}, KillCase{171, 42}, KillCase{172, 13}),
                         seed_name);

}  // namespace
}  // namespace grindid::faults_test
