// A source killed mid-run says nothing on its way out (no FINISHED): the logger and the estimator
// must notice within about a second, log it once, the database must show the stream as cut off
// (running, then silent and lost, never finished), and an estimator that exits when finished
// must end after its grace instead of waiting forever.
#include <csignal>
#include <iostream>

#include "grindid/store/queries.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

using Clock = std::chrono::steady_clock;

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

long long ms_since(Clock::time_point start) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();
}

TEST_F(PipelineTest, SigkillToTheAcquisitionIsNoticedRecordedAndEndsTheEstimator) {
  constexpr int kDomain = 218;
  // Noticed 0.8 s after the last sample plus one 100 ms check; the rest is room for a loaded
  // 2-core machine (and this test's 20 ms log polling).
  constexpr long long kNoticeBoundMs = 2000;
  constexpr double kGraceS = 3.0;
  const auto db_path = scratch("source_loss.db");
  auto& logger = start_logger(kDomain, db_path);
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml",
                              {"--exit-when-finished", "--source-lost-grace-s", "3"});
  // Half real time (~9 s): the kill surely comes mid-stream.
  auto& acquisition = start_sim(kDomain, 2, "0.5");
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 200, 30s)) << "no data recorded";
  ASSERT_TRUE(acquisition.running());
  acquisition.send(SIGKILL);
  const auto killed_at = Clock::now();
  ASSERT_EQ(acquisition.wait_or_kill(10s), 128 + SIGKILL);

  const std::string silent = "source sim-7 silent";
  ASSERT_TRUE(logger.wait_for_log(silent, 10s));
  const auto logger_noticed_ms = ms_since(killed_at);
  ASSERT_TRUE(ukf.wait_for_log(silent, 10s));
  const auto estimator_noticed_ms = ms_since(killed_at);
  std::cout << "silence noticed " << logger_noticed_ms << " ms (logger), " << estimator_noticed_ms
            << " ms (estimator) after SIGKILL\n";
  EXPECT_LE(logger_noticed_ms, kNoticeBoundMs);
  EXPECT_LE(estimator_noticed_ms, kNoticeBoundMs);

  const auto exit_code = ukf.wait_or_kill(20s);
  const auto estimator_exit_ms = ms_since(killed_at);
  std::cout << "estimator exited " << estimator_exit_ms << " ms after SIGKILL (code " << exit_code
            << ")\n";
  EXPECT_EQ(exit_code, 3) << "the documented code of a lost source";
  EXPECT_GE(estimator_exit_ms, static_cast<long long>(kGraceS * 1000) - 200) << "before its grace";
  EXPECT_LE(estimator_exit_ms, static_cast<long long>(kGraceS * 1000) + 5000);
  EXPECT_NE(ukf.log().find("giving up on source sim-7"), std::string::npos);

  ASSERT_TRUE(logger.wait_for_log("source sim-7 lost", 10s));
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);
  // Logged once, not once per check.
  EXPECT_EQ(occurrences(logger.log(), silent), 1u) << logger.log();
  EXPECT_EQ(occurrences(ukf.log(), silent), 1u) << ukf.log();
  EXPECT_EQ(occurrences(logger.log(), "source sim-7 lost"), 1u);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto history =
      store::read_source_status(db, store::RowFilter{std::nullopt, std::string("sim-7"), {}, {}});
  std::vector<std::string> states;
  for (const auto& row : history) states.push_back(row.state + "/" + row.origin);
  EXPECT_EQ(states,
            (std::vector<std::string>{"running/status", "silent/watchdog", "lost/watchdog"}));
  ASSERT_EQ(history.size(), 3u);
  EXPECT_EQ(history[0].source_kind, "sim");
  EXPECT_GE(history[1].quiet_s, 0.8);
  const auto truncated = store::truncated_sources(db);
  ASSERT_EQ(truncated.size(), 1u);
  EXPECT_EQ(truncated[0].source_id, "sim-7");

  // The summary says so (the segment the kill cut short has no settled value: accepted here).
  auto& summary = start("summary", "grindid-summary", {"--db", db_path, "--allow-incomplete"}, -1);
  EXPECT_EQ(summary.wait_or_kill(30s), 0) << summary.log();
  EXPECT_NE(summary.log().find("stream cut off: the source went lost without FINISHED"),
            std::string::npos)
      << summary.log();
}

}  // namespace
}  // namespace grindid::pipeline_test
