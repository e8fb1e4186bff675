// A live acquisition (--source stream, fed by the test at 512 rows/s like a sensor's DAQ program)
// killed with SIGKILL at a moment of its stream and started again a few seconds later on the same
// recording: the restart is a new epoch of the source. The logger and both estimators notice the
// death (the first epoch recorded as lost, never finished), the second epoch is stored complete
// and finished, and the estimators answer every in-contact sample of both.
//
// What "nothing lost" means for the first epoch: a SIGKILL takes with it what the process never
// published (rows still in the FIFO, read but still in its queue), so those are in no table and
// the epoch is marked cut off instead of finished. What it did publish is stored: the first epoch
// is seqs 0..K-1 without a gap or a duplicate, K is at least the count its last progress line
// (at most 0.2 s before the death) reported published, and at most the rows the test handed it.
#include <csignal>
#include <iostream>
#include <regex>
#include <thread>

#include "db_checks.hpp"
#include "grindid/store/queries.hpp"
#include "kill_restart_fixture.hpp"
#include "paced_feeder.hpp"
#include "pause_checks.hpp"
#include "stop_timing.hpp"

namespace grindid::faults_test {
namespace {

using namespace std::chrono_literals;

constexpr const char* kSource = "live-kill";
constexpr double kRowsPerSecond = 512.0;  // the simulation's rate: real time

class AcquisitionKilledAndRestarted : public KillRestartTest {
 protected:
  pipeline_test::Process& start_stream_source(const std::string& name,
                                              const std::string& stdin_path, int domain) {
    return start_with_stdin(
        name, stdin_path, "grindid-acquisition",
        {"--config", faults_config("live_stream.yaml"), "--source", "stream", "--input", "-",
         "--source-id", kSource, "--wait-readers", "3", "--wait-timeout", "30"},
        domain);
  }
};

// The published count of the last progress line ("[..] 1234 samples at 512/s, ..."), -1 if none.
long long last_reported_published(const std::string& log) {
  static const std::regex kProgress(R"(\] (\d+) samples at )");
  long long published = -1;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), kProgress);
       it != std::sregex_iterator(); ++it) {
    published = std::stoll((*it)[1]);
  }
  return published;
}

store::RowFilter stream_filter(const store::StreamKey& stream) {
  store::RowFilter filter;
  filter.source_id = stream.source_id;
  filter.epoch = stream.epoch;
  return filter;
}

TEST_P(AcquisitionKilledAndRestarted, TheRestartIsANewEpochAndWhatWasPublishedIsAnswered) {
  const int domain = GetParam().domain;
  // The pipeline suite's short simulation as a CSV: ~4.6 s at 512 rows/s.
  const auto csv = write_simulation_csv(test_config("short_sim.yaml"));
  const auto expected = short_sim_samples();
  const auto db_path = scratch("acquisition-kill.db");
  // 1 to 2.5 s into the ~4.6 s feed.
  const auto kill_after = kill_moment(1000ms, 2500ms);

  auto& logger = start_logger(domain, db_path);
  // Without --exit-when-finished: they follow both epochs and are stopped with SIGTERM.
  auto& ukf = start_estimator(domain, "estimator_ukf.yaml", {});
  auto& rls = start_estimator(domain, "estimator_rls.yaml", {});
  PacedFeeder feeder(scratch("feed.fifo"), csv, kRowsPerSecond);  // makes the FIFO
  auto& first = start_stream_source("acquisition", scratch("feed.fifo"), domain);
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 1, 30s)) << "the stream did not start";
  std::this_thread::sleep_for(kill_after);
  ASSERT_TRUE(first.running()) << "the stream ended before the kill";
  kill(first);
  feeder.stop();
  const auto handed_over = feeder.rows_written();
  const auto reported_published = last_reported_published(first.log());

  // Each reader notices the death by itself (no sample and no status for 2.5 s: lost).
  const std::string lost = std::string("source ") + kSource + " lost";
  EXPECT_TRUE(logger.wait_for_log(lost, 10s)) << "the logger";
  EXPECT_TRUE(ukf.wait_for_log(lost, 10s)) << "ukf";
  EXPECT_TRUE(rls.wait_for_log(lost, 10s)) << "rls";
  // Lost 2.5 s after the last sample: the logger has long committed what it received of it.
  std::int64_t first_epoch_stored = 0;
  {
    store::Database db(db_path, store::Database::Mode::kReadOnly);
    first_epoch_stored = store::count_samples(db);
  }
  auto& second = start_stream_source("acquisition-restarted", csv, domain);
  EXPECT_EQ(second.wait_or_kill(40s), 0);

  const auto total = first_epoch_stored + static_cast<std::int64_t>(expected);
  EXPECT_TRUE(wait_for_recorded(db_path, total, 2 * total, 30s))
      << "not every sample and estimate was stored";
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(ukf, SIGTERM))) << "ukf";
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(rls, SIGTERM))) << "rls";
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(logger, SIGTERM))) << "the logger";

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  EXPECT_EQ(store::integrity_check(db), "ok");
  const auto streams = store::list_streams(db);
  ASSERT_EQ(streams.size(), 2u);
  // Start-time epochs: the restart's is the later one.
  const auto killed = streams[0].epoch < streams[1].epoch ? streams[0] : streams[1];
  const auto restarted = streams[0].epoch < streams[1].epoch ? streams[1] : streams[0];
  EXPECT_NE(killed.epoch, restarted.epoch);

  // The killed epoch: what it published, from seq 0 without a gap, and cut off.
  const auto killed_samples = store::read_samples(db, stream_filter(killed));
  ASSERT_FALSE(killed_samples.empty());
  EXPECT_EQ(killed_samples.front().seq, 0u);
  EXPECT_EQ(killed_samples.back().seq, killed_samples.size() - 1) << "a gap in the killed epoch";
  EXPECT_GE(static_cast<long long>(killed_samples.size()), reported_published)
      << "samples it reported published are missing";
  EXPECT_GT(reported_published, 0) << first.log();
  EXPECT_LE(killed_samples.size(), handed_over);
  const auto truncated = store::truncated_sources(db);
  ASSERT_EQ(truncated.size(), 1u);
  EXPECT_EQ(truncated[0].epoch, killed.epoch);
  EXPECT_EQ(truncated[0].state, "lost");
  for (const auto& row : store::read_source_status(db, stream_filter(killed))) {
    EXPECT_NE(row.state, "finished");
  }

  // The restarted epoch: complete and finished with its count.
  EXPECT_EQ(store::count_samples(db, stream_filter(restarted)),
            static_cast<std::int64_t>(expected));
  EXPECT_EQ(store::count_samples(db), total);  // each once
  bool finished = false;
  for (const auto& row : store::read_source_status(db, stream_filter(restarted))) {
    if (row.state == "finished") finished = row.samples_published == expected;
  }
  EXPECT_TRUE(finished) << "no FINISHED with " << expected << " samples";
  // Nobody stood still: the restarted stream never fell silent for long, the estimators kept
  // publishing their status every second and the logger its progress every 0.5 s.
  EXPECT_LE(longest_resumed_silence_s(db, restarted), kMaxBlockedSeconds);
  const double status_period_s = 1.0;
  EXPECT_LE(longest_gap_s(status_received_utc_s(db, "ukf")), status_period_s + kMaxBlockedSeconds);
  EXPECT_LE(longest_gap_s(status_received_utc_s(db, "rls")), status_period_s + kMaxBlockedSeconds);
  EXPECT_LE(longest_gap_s(log_line_times_s(logger.log(), "] stored ")), 0.5 + kMaxBlockedSeconds);

  // Both estimators answered every stored sample of both epochs. Of the killed epoch an
  // estimator may also have answered a sample or two the logger never got: the source died
  // between sending its last datagram to one reader and to the other.
  constexpr std::int64_t kLastDatagramSamples = 16;
  for (const std::string estimator : {"ukf", "rls"}) {
    SCOPED_TRACE(estimator);
    EXPECT_EQ(pipeline_test::unanswered_in_contact(db, estimator, kSource), 0);
    for (const auto& stream : {killed, restarted}) {
      auto filter = stream_filter(stream);
      filter.estimator_id = estimator;
      const auto answered = store::count_answered(db, filter);
      const auto stored = store::count_samples(db, stream_filter(stream));
      if (stream.epoch == restarted.epoch) {
        EXPECT_EQ(answered, stored) << "epoch " << stream.epoch;
      } else {
        EXPECT_GE(answered, stored) << "epoch " << stream.epoch;
        EXPECT_LE(answered, stored + kLastDatagramSamples) << "epoch " << stream.epoch;
      }
    }
  }
  EXPECT_NE(ukf.log().find(std::string("source ") + kSource + " started again"), std::string::npos)
      << ukf.log();
  std::cout << "kill " << kill_after.count() << " ms into the stream: " << handed_over
            << " rows handed to the acquisition, " << reported_published
            << " reported published by its last progress line, " << killed_samples.size()
            << " stored from the killed epoch; the restarted epoch " << expected << " of "
            << expected << "\n";
}

INSTANTIATE_TEST_SUITE_P(ThreeKillMoments, AcquisitionKilledAndRestarted,
                         ::testing::Values(KillCase{181, 7}, KillCase{182, 42}, KillCase{183, 13}),
                         seed_name);

}  // namespace
}  // namespace grindid::faults_test
