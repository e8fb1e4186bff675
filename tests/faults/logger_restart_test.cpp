// The logger killed with SIGKILL in the middle of a real-time run and restarted 5 s later on the
// same database: the samples' durable history and the estimates' give the new logger what the
// dead one missed, so the file ends with every sample and every estimate exactly once, the dead
// logger's run marked crashed and the new one's closed; the acquisition ends by itself and every
// process left exits within 2 s of SIGTERM.
#include <csignal>
#include <iostream>
#include <random>
#include <thread>

#include "db_checks.hpp"
#include "grindid/store/queries.hpp"
#include "grindid/store/rows.hpp"
#include "pipeline_fixture.hpp"
#include "stop_timing.hpp"

namespace grindid::faults_test {
namespace {

using namespace std::chrono_literals;
using pipeline_test::PipelineTest;

struct KillCase {
  int domain;
  unsigned seed;  // chooses the kill moment
};

class LoggerKilledAndRestarted : public PipelineTest,
                                 public ::testing::WithParamInterface<KillCase> {};

std::string faults_config(const std::string& file) {
  return std::string(GRINDID_FAULTS_CONFIG_DIR) + "/" + file;
}

// Polls until the file holds samples samples and estimates estimates (or the timeout passes).
bool wait_until_stored(const std::string& db_path, std::int64_t samples, std::int64_t estimates,
                       std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      store::Database db(db_path, store::Database::Mode::kReadOnly);
      if (store::count_samples(db) >= samples && store::count_estimates(db) >= estimates) {
        return true;
      }
    } catch (const store::StoreError&) {
      // Being written: try again.
    }
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

TEST_P(LoggerKilledAndRestarted, StoresEverySampleAndEstimateOnceAndMarksTheRunCrashed) {
  const auto [domain, seed] = GetParam();
  const auto config = faults_config("realtime_sim.yaml");
  const auto expected = simulated_samples(config);
  const std::string source = "sim-11";
  const auto db_path = scratch("restart.db");
  // 1.5 to 4 s into the ~11 s stream, so the restart 5 s later still meets it running.
  std::mt19937 random(seed);
  const auto kill_after =
      std::chrono::milliseconds(std::uniform_int_distribution<int>(1500, 4000)(random));

  auto* logger = &start_logger(domain, db_path);
  // Without --exit-when-finished: it is stopped with SIGTERM at the end, and timed.
  auto& rls = start_estimator(domain, "estimator_rls.yaml", {});
  auto& acquisition = start_sim(domain, 2, "1", config);
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 1, 30s)) << "the stream did not start";
  std::this_thread::sleep_for(kill_after);
  ASSERT_TRUE(acquisition.running()) << "the stream ended before the kill";
  logger->send(SIGKILL);
  ASSERT_EQ(logger->wait_or_kill(10s), 128 + SIGKILL);
  std::this_thread::sleep_for(5s);
  const bool stream_still_running = acquisition.running();
  logger = &start("logger-restarted", "grindid-logger",
                  {"--config", test_config("logger_fast.yaml"), "--db", db_path}, domain);

  // The acquisition ends by itself: the stream (~11 s), then at most its ack_timeout_s (2 s)
  // for the dead logger's acknowledgements.
  EXPECT_EQ(acquisition.wait_or_kill(40s), 0);
  EXPECT_TRUE(wait_until_stored(db_path, static_cast<std::int64_t>(expected),
                                static_cast<std::int64_t>(expected), 30s))
      << "the restarted logger did not receive every sample and estimate";

  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(rls, SIGTERM))) << "the estimator";
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(*logger, SIGTERM))) << "the restarted logger";

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  EXPECT_EQ(store::integrity_check(db), "ok");
  const auto samples = pipeline_test::sample_seqs(db, source);
  EXPECT_EQ(samples.size(), expected);
  EXPECT_EQ(store::count_samples(db), static_cast<std::int64_t>(expected));  // each once
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples.front(), 0u);
  EXPECT_TRUE(pipeline_test::contiguous(samples));
  const auto estimates = pipeline_test::estimate_seqs(db, "rls", source);
  EXPECT_EQ(estimates.size(), expected);
  EXPECT_EQ(store::count_estimates(db), static_cast<std::int64_t>(expected));
  EXPECT_TRUE(pipeline_test::contiguous(estimates));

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
                         [](const auto& info) { return "seed" + std::to_string(info.param.seed); });

}  // namespace
}  // namespace grindid::faults_test
