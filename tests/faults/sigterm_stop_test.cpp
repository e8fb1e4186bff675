// SIGTERM while a dead reader holds unacknowledged data: the logger is killed mid-run, so the
// acquisition's and the estimator's writers have a matched reader that will never acknowledge
// (until its lease expires: 20 s with Fast DDS's default). Both must still exit within 2 s of
// SIGTERM: their final acknowledgement waits are cut short by the stop, and deleting a writer with
// unacknowledged samples must not hang (Fast DDS 2.9's heartbeat spin).
#include <csignal>
#include <thread>

#include "pipeline_fixture.hpp"
#include "stop_timing.hpp"

namespace grindid::faults_test {
namespace {

using namespace std::chrono_literals;
using pipeline_test::PipelineTest;

TEST_F(PipelineTest, SigtermStopsEveryProcessWhileADeadReaderHoldsUnacknowledgedData) {
  constexpr int kDomain = 173;
  const auto db_path = scratch("dead-reader.db");
  auto& logger = start_logger(kDomain, db_path);
  auto& rls = start_estimator(kDomain, "estimator_rls.yaml", {});
  auto& acquisition =
      start_sim(kDomain, 2, "1", std::string(GRINDID_FAULTS_CONFIG_DIR) + "/realtime_sim.yaml");
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 500, 30s)) << "no data recorded";
  logger.send(SIGKILL);
  ASSERT_EQ(logger.wait_or_kill(10s), 128 + SIGKILL);
  // Long enough for the writers to have sent samples (~150) the dead reader will never
  // acknowledge, short of any lease that would unmatch it first.
  std::this_thread::sleep_for(300ms);
  ASSERT_TRUE(acquisition.running()) << "the stream ended before the stop";

  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(acquisition, SIGTERM))) << "the acquisition";
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(rls, SIGTERM))) << "the estimator";
  EXPECT_NE(acquisition.log().find("stopped after"), std::string::npos) << acquisition.log();
}

}  // namespace
}  // namespace grindid::faults_test
