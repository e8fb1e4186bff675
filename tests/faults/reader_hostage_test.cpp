// A foreign reader that never acknowledges cannot hold the source hostage: a reliable reader with
// a tiny KEEP_ALL history that it never takes from (built here, not a grindid service) matches a
// real-time acquisition. The acquisition must keep publishing at the sensor's rate (the logger,
// a normal reader, receives every published sample, and what the source produced is exactly
// published + counted queue overflows + counted leftovers), and exit within 2 s of SIGTERM.
// With the samples writer's former KEEP_ALL history (2 s here, hostage_sim.yaml) the writer
// blocked for good once that history was full, and the stream stopped at ~1024 samples.
#include <csignal>
#include <iostream>
#include <string>

#include "db_checks.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "pipeline_fixture.hpp"
#include "stop_timing.hpp"
#include "support/hostage_reader.hpp"

namespace grindid::faults_test {
namespace {

using namespace std::chrono_literals;
using pipeline_test::number_after;
using pipeline_test::PipelineTest;

// Samples the foreign reader can hold; it never takes any, so it stops acknowledging once full.
constexpr int kHostageSamples = 4;

// The acquisition's final summary line (the last "finished: ..." of its log).
std::string final_summary(const std::string& log) {
  const auto at = log.rfind("finished: ");
  return at == std::string::npos ? std::string() : log.substr(at, log.find('\n', at) - at);
}

TEST_F(PipelineTest, AReaderThatNeverAcknowledgesDoesNotHoldTheSourceHostage) {
  constexpr int kDomain = 200;
  const auto config = std::string(GRINDID_FAULTS_CONFIG_DIR) + "/hostage_sim.yaml";
  const std::string source = "sim-11";
  const auto expected = simulated_samples(config);
  const auto db_path = scratch("hostage.db");

  dds::load_qos_profiles(dds::default_qos_file());
  dds::Participant participant(dds::ParticipantOptions{kDomain});
  test::HostageReader hostage(participant, kHostageSamples);
  auto& logger = start_logger(kDomain, db_path);
  // Two sample readers: the logger and the hostage, so the hostage is matched from the start.
  auto& acquisition = start_sim(kDomain, 2, "1", config);

  // 4000 samples (~8 s at 512 Hz): four times the 1024-sample history the hostage would have
  // filled, with the stream still running (5734 in all).
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 4000, 40s))
      << "the stream stalled behind the hostage reader; acquisition log:\n"
      << acquisition.log();
  EXPECT_EQ(hostage.matched_writers(), 1u) << "the hostage reader was not matched";
  ASSERT_TRUE(acquisition.running()) << "the stream ended before the stop";

  const auto stop = stop_and_time(acquisition, SIGTERM);
  EXPECT_TRUE(exited_cleanly_in_time(stop)) << "the acquisition\n" << acquisition.log();

  const auto summary = final_summary(acquisition.log());
  ASSERT_FALSE(summary.empty()) << acquisition.log();
  std::cout << summary << "\n";
  const auto published = number_after(summary, "finished: ");
  const auto from_source = number_after(summary, "from the source ");
  const auto overflows = number_after(summary, "queue overflows ");
  const auto unpublished = number_after(summary, "unpublished at the end ");
  ASSERT_GE(published, 4000) << summary;
  ASSERT_GE(overflows, 0) << summary;
  ASSERT_GE(unpublished, 0) << summary;
  EXPECT_LT(from_source, static_cast<long long>(expected)) << "stopped before the stream's end";
  // Nothing the source produced is unaccounted for.
  EXPECT_EQ(from_source, published + overflows + unpublished) << summary;

  // The logger, a normal reader, has every published sample exactly once.
  EXPECT_TRUE(wait_for_recorded_samples(db_path, published, 10s));
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(logger, SIGTERM))) << "the logger";
  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto seqs = pipeline_test::sample_seqs(db, source);
  EXPECT_EQ(static_cast<long long>(seqs.size()), published);
  ASSERT_FALSE(seqs.empty());
  EXPECT_EQ(seqs.front(), 0u);
  EXPECT_TRUE(pipeline_test::contiguous(seqs));
}

}  // namespace
}  // namespace grindid::faults_test
