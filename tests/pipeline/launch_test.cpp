// grindid-launch with the real services: a whole run ends by itself in order and prints the
// summary; Ctrl-C stops every process and still leaves a closed database.
#include <csignal>

#include "db_checks.hpp"
#include "grindid/store/queries.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

TEST_F(PipelineTest, LaunchRunsTheShortDemoToItsEndAndPrintsTheSummary) {
  constexpr int kDomain = 66;
  const auto db_path = scratch("launch.db");
  auto& launch = start("launch", "grindid-launch",
                       {test_config("launch_short.yaml"), "--set", "db=" + db_path, "--set",
                        "checkpoints=" + scratch("checkpoints"), "--color", "never"},
                       kDomain);
  ASSERT_EQ(launch.wait_or_kill(90s), 0);
  const auto log = launch.log();
  // Every child got the launcher's domain, and its lines carry its name.
  EXPECT_NE(log.find("--domain 66"), std::string::npos);
  EXPECT_NE(log.find("logger      | "), std::string::npos) << log;
  EXPECT_NE(log.find("acquisition | "), std::string::npos);
  // The order of the end: source, then workers, then the advisor (a service), then the
  // recorder, then the summary.
  const auto sources_ended = log.find("the sources ended");
  const auto workers_finished = log.find("the workers finished; stopping the services");
  const auto services_stopped = log.find("the services stopped; stopping the recorders");
  const auto summary = log.find("summary     | source sim-7");
  ASSERT_NE(sources_ended, std::string::npos);
  ASSERT_NE(workers_finished, std::string::npos) << log;
  ASSERT_NE(services_stopped, std::string::npos) << log;
  ASSERT_NE(summary, std::string::npos) << log;
  EXPECT_NE(log.find("advisor stopping: "), std::string::npos) << log;
  EXPECT_LT(sources_ended, workers_finished);
  EXPECT_LT(workers_finished, services_stopped);
  EXPECT_LT(log.find("advisor stopping: "), services_stopped);
  EXPECT_LT(services_stopped, log.find("stopping: draining"));
  EXPECT_LT(services_stopped, summary);
  EXPECT_NE(log.find("summary     |   ukf (ukf)"), std::string::npos);
  EXPECT_NE(log.find("summary     |   rls (rls)"), std::string::npos);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  EXPECT_EQ(store::count_samples(db), static_cast<std::int64_t>(short_sim_samples()));
  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_TRUE(runs[0].ended_utc);
  EXPECT_EQ(runs[0].domain_id, kDomain);
}

TEST_F(PipelineTest, CtrlCToTheLauncherStopsEveryProcessAndClosesTheRun) {
  constexpr int kDomain = 67;
  const auto db_path = scratch("interrupted.db");
  auto& launch =
      start("launch", "grindid-launch",
            {test_config("launch_short.yaml"), "--set", "db=" + db_path, "--set",
             "checkpoints=" + scratch("checkpoints"), "--set", "speed=0.5", "--color", "never"},
            kDomain);
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 200, 30s)) << launch.log();
  launch.send(SIGINT);
  EXPECT_EQ(launch.wait_or_kill(30s), 130);
  const auto log = launch.log();
  EXPECT_EQ(log.find("summary     |"), std::string::npos);  // no after-commands when stopped
  for (const std::string child : {"logger", "ukf", "rls", "advisor", "acquisition"}) {
    const bool reaped = log.find(child + " ended") != std::string::npos ||
                        log.find(child + " failed") != std::string::npos;
    EXPECT_TRUE(reaped) << child << " was not reaped:\n" << log;
  }
  store::Database db(db_path, store::Database::Mode::kReadOnly);
  EXPECT_EQ(store::integrity_check(db), "ok");
  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_TRUE(runs[0].ended_utc);  // the logger was stopped last, with SIGTERM
  EXPECT_EQ(runs[0].samples_stored, store::count_samples(db));
  EXPECT_TRUE(contiguous(sample_seqs(db, "sim-7")));
}

}  // namespace
}  // namespace grindid::pipeline_test
