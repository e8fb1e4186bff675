// The ukf estimator killed with SIGKILL at a moment of a real-time run and restarted at once
// with the same id and checkpoint folder: it resumes from its checkpoint and answers what it
// missed from the samples' durable history, so the file ends with every sample once and an
// estimate of every sample from each estimator; no process stood still for more than 2 s on the
// way, and each exits within 2 s of SIGTERM.
//
// At once, not after systemd's RestartSec=2: the logger stores an estimator's estimates only
// from the participant that first published them while that one's writer is matched
// (dds/stream_origin.hpp), which for a killed one lasts its 1.5 s lease. The restarted process
// answers the history within a few hundred ms; the logger holds those answers until the dead
// writer is dropped (services/logger/held_rows.hpp). Before that hold, they were refused as
// foreign and never came again (an immediate restart left 174 in-contact samples unanswered).
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "grindid/store/queries.hpp"
#include "kill_restart_fixture.hpp"
#include "pause_checks.hpp"
#include "stop_timing.hpp"

namespace grindid::faults_test {
namespace {

using namespace std::chrono_literals;

class EstimatorKilledAndRestarted : public KillRestartTest {};

double utc_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

TEST_P(EstimatorKilledAndRestarted, ResumesFromItsCheckpointAndAnswersEverySample) {
  const int domain = GetParam().domain;
  // The pipeline suite's short simulation: ~4.6 s at --speed 1.
  const auto config = test_config("short_sim.yaml");
  const auto expected = simulated_samples(config);
  const std::string source = "sim-7";
  const auto db_path = scratch("estimator-kill.db");
  const auto checkpoint = scratch("checkpoints") + "/ukf.checkpoint";
  // After its first checkpoint (about 1 s after its first answer), 0 to 1 s more: at most
  // ~2.5 s into the ~4.6 s stream, so the restart mostly meets it running.
  const auto kill_after = kill_moment(0ms, 1000ms);

  auto& logger = start_logger(domain, db_path);
  // Without --exit-when-finished: stopped with SIGTERM at the end, and timed.
  auto& rls = start_estimator(domain, "estimator_rls.yaml", {});
  auto* ukf = &start_estimator(domain, "estimator_ukf.yaml", {});
  auto& acquisition = start_sim(domain, 3, "1", config);
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 1, 30s)) << "the stream did not start";
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!std::filesystem::exists(checkpoint) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(std::filesystem::exists(checkpoint)) << "no checkpoint written";
  std::this_thread::sleep_for(kill_after);
  ASSERT_TRUE(acquisition.running()) << "the stream ended before the kill";
  kill(*ukf);
  const bool stream_still_running = acquisition.running();
  const double restarted_utc = utc_now_s();
  ukf = &start_estimator(domain, "estimator_ukf.yaml", {}, "ukf-restarted");

  // The stream, then its final wait for acknowledgements: the dead reader holds it up only until
  // the 1.5 s lease drops it.
  EXPECT_EQ(acquisition.wait_or_kill(40s), 0);
  EXPECT_TRUE(wait_for_recorded(db_path, static_cast<std::int64_t>(expected),
                                static_cast<std::int64_t>(2 * expected), 30s))
      << "not every sample and estimate was stored";
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(rls, SIGTERM))) << "rls";
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(*ukf, SIGTERM))) << "the restarted ukf";
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(logger, SIGTERM))) << "the logger";

  const auto log = ukf->log();
  const std::string resumed = "resumed from checkpoint " + checkpoint + " at seq ";
  EXPECT_NE(log.find(resumed), std::string::npos) << log;
  const auto resumed_at = pipeline_test::number_after(log, resumed);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  expect_every_sample_stored_and_answered(db, source, expected, {"ukf", "rls"});

  // Nobody stood still: the stream never went lost or silent for long, rls and each ukf process
  // kept publishing their status every second, the logger its progress every 0.5 s.
  const auto streams = store::list_streams(db);
  ASSERT_EQ(streams.size(), 1u);
  EXPECT_TRUE(store::truncated_sources(db).empty());
  const double silence = longest_resumed_silence_s(db, streams[0]);
  EXPECT_LE(silence, kMaxBlockedSeconds) << "the acquisition's samples stopped";
  std::vector<double> before_kill, after_restart;
  for (const double t : status_received_utc_s(db, "ukf")) {
    (t < restarted_utc ? before_kill : after_restart).push_back(t);
  }
  const double status_period_s = 1.0;
  const double ukf_gap = std::max(longest_gap_s(before_kill), longest_gap_s(after_restart));
  const double rls_gap = longest_gap_s(status_received_utc_s(db, "rls"));
  const double logger_gap = longest_gap_s(log_line_times_s(logger.log(), "] stored "));
  EXPECT_LE(ukf_gap, status_period_s + kMaxBlockedSeconds) << "ukf";
  EXPECT_LE(rls_gap, status_period_s + kMaxBlockedSeconds) << "rls";
  EXPECT_LE(logger_gap, 0.5 + kMaxBlockedSeconds) << "the logger";
  std::cout << "kill " << kill_after.count() << " ms after the first checkpoint; stream "
            << (stream_still_running ? "still running" : "already ended")
            << " at the restart; resumed at seq " << resumed_at << " of " << expected
            << "; longest silence of the stream " << silence << " s, status gaps ukf " << ukf_gap
            << " s, rls " << rls_gap << " s, logger progress gap " << logger_gap << " s\n";
}

INSTANTIATE_TEST_SUITE_P(ThreeKillMoments, EstimatorKilledAndRestarted,
                         ::testing::Values(KillCase{178, 7}, KillCase{179, 42}, KillCase{180, 13}),
                         seed_name);

}  // namespace
}  // namespace grindid::faults_test
