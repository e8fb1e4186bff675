// Real executables on a real domain: grindid-acquisition -> grindid-estimator(s) -> this test's
// subscriber. Every estimate must arrive exactly once, for every sample, in seq order.
#include <gtest/gtest.h>

#include <memory>
#include <thread>

#include "grindid/dds/qos_profiles.hpp"
#include "grindid/estimation/estimator.hpp"
#include "grindid/sim/grinding_simulator.hpp"
#include "grindid/sim/simulation_csv.hpp"
#include "stream_collector.hpp"
#include "support/hostage_reader.hpp"
#include "support/logged_process.hpp"
#include "support/scratch_dir.hpp"
#include "test_domains.hpp"

namespace grindid::test {
namespace {

using namespace std::chrono_literals;

const std::string kData = GRINDID_TEST_DATA_DIR;

class PipelineBlackbox : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dds::load_qos_profiles(dds::default_qos_file()); }

  void TearDown() override {
    bool killed = false;
    for (auto& child : children_) {
      if (child->running()) child->kill();
      killed = killed || child->killed();
    }
    if (killed) clean_fastdds_shm();
  }

  LoggedProcess& start(const std::string& exe, std::vector<std::string> args,
                       const std::string& log_name) {
    if (exe == GRINDID_ESTIMATOR_EXE) {
      // Checkpoints in this test's own folder, never the working directory's.
      args.push_back("--checkpoint-dir");
      args.push_back(grindid::test::process_scratch_dir().file(log_name + "-checkpoints"));
    }
    args.insert(args.begin(), exe);
    const std::string log = grindid::test::process_scratch_dir().file(log_name + ".log");
    children_.push_back(std::make_unique<LoggedProcess>(args, log));
    return *children_.back();
  }

  // Waits for a clean exit; on failure the child's log explains why.
  void expect_clean_exit(LoggedProcess& child, std::chrono::milliseconds timeout,
                         const std::string& what) {
    const bool exited = child.wait(timeout).has_value();
    EXPECT_TRUE(exited) << what << " still running; log:\n" << child.log();
    if (exited) {
      EXPECT_EQ(child.exit_code(), 0) << what << " log:\n" << child.log();
    }
  }

  std::vector<std::unique_ptr<LoggedProcess>> children_;
};

TEST_F(PipelineBlackbox, TwoEstimatorsAnswerEverySampleExactlyOnce) {
  const int domain = domains::kPipeline;
  StreamCollector collector(domain);
  const std::string d = std::to_string(domain);
  auto& ukf = start(GRINDID_ESTIMATOR_EXE,
                    {"--domain", d, "--id", "ukf-a", "--algorithm", "ukf", "--exit-when-finished",
                     "--wait-readers", "1"},
                    "pipeline_ukf");
  auto& rls = start(GRINDID_ESTIMATOR_EXE,
                    {"--domain", d, "--id", "rls-b", "--algorithm", "rls", "--exit-when-finished",
                     "--skip-no-contact", "--wait-readers", "1"},
                    "pipeline_rls");
  // Each estimator waits for the collector's estimate reader (--wait-readers 1), so it cannot
  // answer the short stream and exit before the collector discovered it. The acquisition waits
  // for three sample readers (both estimators and the collector), so no early sample is lost.
  auto& acquisition = start(GRINDID_ACQUISITION_EXE,
                            {"--config", kData + "/short_sim.yaml", "--domain", d, "--speed", "0",
                             "--wait-readers", "3", "--source-id", "pipeline"},
                            "pipeline_acquisition");
  expect_clean_exit(acquisition, 30s, "grindid-acquisition");
  expect_clean_exit(ukf, 20s, "grindid-estimator ukf-a");
  expect_clean_exit(rls, 20s, "grindid-estimator rls-b");

  const auto finished = collector.finished("pipeline");
  ASSERT_TRUE(finished) << "no FINISHED status";
  const std::uint64_t n = finished->samples_published();
  ASSERT_GT(n, 500u);
  EXPECT_TRUE(is_contiguous(collector.sample_seqs(), 0, n - 1));

  for (const char* id : {"ukf-a", "rls-b"}) {
    // The estimators waited for acknowledgements before exiting: nothing may be in flight.
    EXPECT_TRUE(is_contiguous(collector.answered_seqs(id), 0, n - 1)) << id;
    const auto status = collector.last_status(id);
    ASSERT_TRUE(status) << id;
    EXPECT_TRUE(status->finished()) << id;
    EXPECT_EQ(status->samples_received(), n) << id;
    EXPECT_EQ(status->samples_missed(), 0u) << id;
    EXPECT_EQ(status->source_id(), "pipeline") << id;
    EXPECT_EQ(status->updates() + status->skipped() + status->rejected(), n) << id;
  }

  // Flags follow the samples: fused in contact, skipped outside it, where the skipped samples go
  // as runs (the seqs above) and no estimate answers a sample out of contact.
  const auto samples = collector.samples();  // seq i at i: contiguous from 0 (above)
  ASSERT_EQ(samples.size(), n);
  std::size_t updated = 0;
  for (const auto& estimate : collector.estimates("rls-b")) {
    ASSERT_LT(estimate.seq(), n);
    const auto& sample = samples[estimate.seq()];
    EXPECT_EQ(estimate.stamp_s(), sample.stamp_s());
    EXPECT_TRUE(sample.in_contact()) << "seq " << estimate.seq();
    if (estimate.flags() & estimation::kUpdated) ++updated;
  }
  EXPECT_GT(updated, 300u);            // about 1.2 s of contact at 512 Hz
  EXPECT_GT(collector.skipped(), 0u);  // the samples before and after the contact
  EXPECT_EQ(collector.truths().size(), 1u);
  EXPECT_EQ(collector.truths().at(0).stiffness(), 1.64e4);
}

// The status carries every counter of the estimator: reopened is the number of estimates flagged
// reopened (the second contact reopens the covariance at least once).
TEST_F(PipelineBlackbox, StatusCarriesTheReopenedCount) {
  const int domain = domains::kStatusCounters;
  StreamCollector collector(domain);
  const std::string d = std::to_string(domain);
  auto& rls = start(GRINDID_ESTIMATOR_EXE,
                    {"--domain", d, "--id", "rls-r", "--algorithm", "rls", "--exit-when-finished",
                     "--wait-readers", "1"},
                    "status_rls");
  auto& acquisition = start(GRINDID_ACQUISITION_EXE,
                            {"--config", kData + "/two_contacts_sim.yaml", "--domain", d, "--speed",
                             "0", "--wait-readers", "2", "--source-id", "two"},
                            "status_acquisition");
  expect_clean_exit(acquisition, 30s, "grindid-acquisition");
  expect_clean_exit(rls, 20s, "grindid-estimator rls-r");

  const auto finished = collector.finished("two");
  ASSERT_TRUE(finished) << "no FINISHED status";
  const auto estimates = collector.estimates("rls-r");
  ASSERT_EQ(collector.answered_seqs("rls-r").size(), finished->samples_published());
  std::uint64_t reopened = 0, repaired = 0;
  for (const auto& e : estimates) {
    if (e.flags() & estimation::kReopened) ++reopened;
    if (e.flags() & estimation::kCovarianceRepaired) ++repaired;
  }
  EXPECT_GE(reopened, 1u);
  const auto status = collector.last_status("rls-r");
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->finished());
  EXPECT_EQ(status->reopened(), reopened);
  EXPECT_EQ(status->repaired(), repaired);
}

TEST_F(PipelineBlackbox, SecondEstimatorJoinsMidRun) {
  const int domain = domains::kMidRunJoin;
  StreamCollector collector(domain);
  const std::string d = std::to_string(domain);
  auto& first =
      start(GRINDID_ESTIMATOR_EXE,
            {"--domain", d, "--id", "early", "--exit-when-finished", "--wait-readers", "1"},
            "midrun_early");
  auto& acquisition =
      start(GRINDID_ACQUISITION_EXE,
            {"--config", kData + "/mid_run_sim.yaml", "--domain", d, "--wait-readers", "2"},
            "midrun_acquisition");
  // Join once the stream is flowing (real time, ~3 s in all).
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (collector.sample_seqs().size() < 500 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_GE(collector.sample_seqs().size(), 500u) << acquisition.log();
  auto& late = start(GRINDID_ESTIMATOR_EXE,
                     {"--domain", d, "--id", "late", "--algorithm", "rls", "--exit-when-finished",
                      "--wait-readers", "1"},
                     "midrun_late");
  expect_clean_exit(acquisition, 20s, "grindid-acquisition");
  expect_clean_exit(first, 20s, "grindid-estimator early");
  expect_clean_exit(late, 20s, "grindid-estimator late");

  const auto finished = collector.finished("sim-6");
  ASSERT_TRUE(finished);
  const std::uint64_t n = finished->samples_published();
  EXPECT_TRUE(is_contiguous(collector.answered_seqs("early"), 0, n - 1));
  const auto late_seqs = collector.answered_seqs("late");
  ASSERT_FALSE(late_seqs.empty()) << late.log();
  // It joined after 500 samples, but the samples' durable history gave it those as well.
  EXPECT_EQ(late_seqs.front(), 0u);
  EXPECT_TRUE(is_contiguous(late_seqs, 0, n - 1));
  const auto status = collector.last_status("late");
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->finished());
  EXPECT_EQ(status->samples_received(), n - late_seqs.front());
  EXPECT_EQ(status->samples_missed(), 0u);
}

TEST_F(PipelineBlackbox, ReplayPublishesTheCsvRows) {
  const int domain = domains::kReplay;
  sim::SimulationConfig config;
  config.levels.resize(1);
  config.approach_s = 0.2;
  config.contact_s = 0.5;
  config.gap_s = 0.2;
  config.seed = 11;
  const std::string csv = grindid::test::process_scratch_dir().file("grindid_replay_run.csv");
  sim::write_simulation_csv(config, csv);
  sim::GrindingSimulator simulator(config);
  std::vector<sim::SimSample> expected;
  while (auto s = simulator.next()) expected.push_back(*s);

  StreamCollector collector(domain);
  auto& acquisition = start(GRINDID_ACQUISITION_EXE,
                            {"--source", "replay", "--input", csv, "--domain",
                             std::to_string(domain), "--speed", "0", "--wait-readers", "1"},
                            "replay_acquisition");
  expect_clean_exit(acquisition, 30s, "grindid-acquisition");
  const auto finished = collector.finished("replay-grindid_replay_run");
  ASSERT_TRUE(finished) << acquisition.log();
  ASSERT_EQ(finished->samples_published(), expected.size());
  EXPECT_EQ(finished->source_kind(), "replay");
  const auto samples = collector.samples();
  ASSERT_EQ(samples.size(), expected.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ASSERT_EQ(samples[i].seq(), i);
    EXPECT_NEAR(samples[i].stamp_s(), expected[i].time_s, 1e-9);
    EXPECT_NEAR(samples[i].force_n(), expected[i].force_n,
                1e-9 + 1e-9 * std::abs(expected[i].force_n));
    EXPECT_EQ(samples[i].in_contact(), expected[i].in_contact);
  }
}

// --speed 0 is paced by the readers, not by a blocking history: with a 64-sample history (two
// KEEP_LAST batches of up to 256) the acquisition waits for every reader's acknowledgements after
// each batch, so neither the estimator nor this test's reader misses a sample of a stream ~40
// times the history.
TEST_F(PipelineBlackbox, SpeedZeroWaitsForAcknowledgementsInsteadOfOverwriting) {
  const int domain = domains::kSpeedZeroAckWindow;
  StreamCollector collector(domain);
  const std::string d = std::to_string(domain);
  auto& rls = start(GRINDID_ESTIMATOR_EXE,
                    {"--domain", d, "--id", "rls-w", "--algorithm", "rls", "--exit-when-finished",
                     "--wait-readers", "1"},
                    "window_rls");
  auto& acquisition = start(GRINDID_ACQUISITION_EXE,
                            {"--config", kData + "/small_history_sim.yaml", "--domain", d,
                             "--wait-readers", "2", "--source-id", "window"},
                            "window_acquisition");
  expect_clean_exit(acquisition, 60s, "grindid-acquisition");
  expect_clean_exit(rls, 20s, "grindid-estimator rls-w");
  EXPECT_NE(acquisition.log().find("readers acknowledge every 1 batch(es) of up to 256 samples"),
            std::string::npos)
      << acquisition.log();

  const auto finished = collector.finished("window");
  ASSERT_TRUE(finished) << "no FINISHED status";
  const std::uint64_t n = finished->samples_published();
  ASSERT_GT(n, 2000u);
  EXPECT_TRUE(is_contiguous(collector.sample_seqs(), 0, n - 1));
  EXPECT_TRUE(is_contiguous(collector.answered_seqs("rls-w"), 0, n - 1));
  const auto status = collector.last_status("rls-w");
  ASSERT_TRUE(status);
  EXPECT_EQ(status->samples_received(), n);
  EXPECT_EQ(status->samples_missed(), 0u);
}

// While the acquisition waits for its last acknowledgements (here from a reader that never
// acknowledges, for service.ack_timeout_s, 2 s), its RUNNING status goes on at its cadence
// (0.2 s here), so its readers hear a source that waits, not one that is gone (the advisor's
// silence rule); its FINISHED still comes after the wait. Without the status in the wait, at most
// one status of the normal cadence falls between the last sample and FINISHED.
TEST_F(PipelineBlackbox, TheStatusGoesOnWhileTheSourceWaitsForItsLastAcknowledgements) {
  const int domain = domains::kStatusWhileWaiting;
  StreamCollector collector(domain);
  dds::Participant participant(
      dds::ParticipantOptions{domain, dds::kParticipantProfile, "test-hostage"});
  HostageReader hostage(participant, 4);
  auto& acquisition = start(GRINDID_ACQUISITION_EXE,
                            {"--config", kData + "/slow_reader_sim.yaml", "--domain",
                             std::to_string(domain), "--wait-readers", "2", "--source-id", "waits"},
                            "waits_acquisition");
  expect_clean_exit(acquisition, 30s, "grindid-acquisition");
  EXPECT_NE(acquisition.log().find("not every sample was acknowledged"), std::string::npos)
      << acquisition.log();
  ASSERT_TRUE(collector.finished("waits")) << "no FINISHED status";
  EXPECT_EQ(collector.sample_seqs().size(), collector.finished("waits")->samples_published());
  // About 2 s / 0.2 s = 10; at least 4 on a loaded machine.
  EXPECT_GE(collector.running_between_last_sample_and_finished("waits"), 4u);
}

// Start-up failures: nonzero exit and a message naming the cause.
struct FailureCase {
  const char* name;
  const char* exe;
  std::vector<std::string> args;
  const char* message;
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const FailureCase& c, std::ostream* out) {
  *out << c.name;
}

class StartupFailure : public ::testing::TestWithParam<FailureCase> {};

TEST_P(StartupFailure, ExitsNonzeroNamingTheCause) {
  const auto& c = GetParam();
  std::vector<std::string> argv{c.exe};
  for (const auto& arg : c.args) {
    argv.push_back(arg.rfind("@DATA/", 0) == 0 ? kData + arg.substr(5) : arg);
  }
  std::string output;
  const int code =
      run_to_exit(argv, grindid::test::process_scratch_dir().file(std::string(c.name) + ".log"),
                  std::chrono::seconds(20), output);
  EXPECT_NE(code, 0) << output;
  EXPECT_LT(code, 128) << "killed or crashed: " << output;
  EXPECT_NE(output.find(c.message), std::string::npos) << "output lacks '" << c.message << "':\n"
                                                       << output;
}

const std::string kBadDomain = std::to_string(domains::kBadProfile);
const std::string kNoReadersDomain = std::to_string(domains::kNoReadersProcess);

INSTANTIATE_TEST_SUITE_P(
    Services, StartupFailure,
    ::testing::Values(
        FailureCase{"acquisition_bad_profile",
                    GRINDID_ACQUISITION_EXE,
                    {"--config", "@DATA/bad_profile.yaml", "--domain", kBadDomain},
                    "no_such_participant_profile"},
        FailureCase{"estimator_bad_profile",
                    GRINDID_ESTIMATOR_EXE,
                    {"--config", "@DATA/bad_profile.yaml", "--domain", kBadDomain},
                    "no_such_participant_profile"},
        FailureCase{
            "acquisition_domain_cli", GRINDID_ACQUISITION_EXE, {"--domain", "300"}, "--domain"},
        FailureCase{"estimator_domain_cli", GRINDID_ESTIMATOR_EXE, {"--domain", "300"}, "--domain"},
        FailureCase{"acquisition_domain_config",
                    GRINDID_ACQUISITION_EXE,
                    {"--config", "@DATA/bad_domain.yaml"},
                    "bad_domain.yaml:2: dds.domain"},
        FailureCase{"estimator_domain_config",
                    GRINDID_ESTIMATOR_EXE,
                    {"--config", "@DATA/bad_domain.yaml"},
                    "bad_domain.yaml:2: dds.domain"},
        FailureCase{
            "estimator_bad_algorithm", GRINDID_ESTIMATOR_EXE, {"--algorithm", "ukff"}, "ukff"},
        FailureCase{"acquisition_no_readers",
                    GRINDID_ACQUISITION_EXE,
                    {"--domain", kNoReadersDomain, "--wait-readers", "1", "--wait-timeout", "0.3"},
                    "sample reader(s) matched"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace grindid::test
