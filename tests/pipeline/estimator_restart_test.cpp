// An estimator killed with SIGKILL in the middle of a real-time run and restarted with the same
// id a few seconds later resumes from its checkpoint: it says so in its log, its first estimates
// after the restart carry the `resumed` flag in the database, it answers the samples it missed
// from the samples' durable history, and in the end the database holds an estimate of every
// sample from it, the same as those of an identical estimator that ran uninterrupted alongside.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "db_checks.hpp"
#include "grindid/checkpoint/checkpoint_file.hpp"
#include "grindid/estimation/estimator.hpp"
#include "grindid/store/queries.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

class EstimatorRestartTest : public PipelineTest {
 protected:
  Process& start_ukf(int domain, const std::string& id, const std::string& process_name) {
    return start(process_name, "grindid-estimator",
                 {"--config", test_config("estimator_ukf.yaml"), "--id", id, "--checkpoint-dir",
                  scratch("checkpoints"), "--exit-when-finished"},
                 domain);
  }
};

struct Row {
  double stiffness, damping, stiffness_sd, damping_sd, nis;
  std::uint32_t flags;
};

std::map<std::uint64_t, Row> estimates_of(store::Database& db, const std::string& estimator) {
  auto q = db.prepare(
      "SELECT seq, stiffness, damping, stiffness_sd, damping_sd, nis, flags FROM estimates "
      "WHERE estimator_id = ?1");
  q.bind(1, estimator);
  std::map<std::uint64_t, Row> rows;
  while (q.step()) {
    rows[static_cast<std::uint64_t>(q.column_int64(0))] =
        Row{q.column_double(1), q.column_double(2), q.column_double(3),
            q.column_double(4), q.column_double(5), static_cast<std::uint32_t>(q.column_int64(6))};
  }
  return rows;
}

TEST_F(EstimatorRestartTest, AKilledEstimatorResumesFromItsCheckpointAndMissesNothing) {
  // The range given for these tests (260-269) is beyond Fast DDS's 0..232 (port arithmetic), so one
  // unused id below it.
  constexpr int kDomain = 187;
  const auto db_path = scratch("restart.db");
  const auto expected = simulated_samples(test_config("restart_sim.yaml"));
  const std::string checkpoint = scratch("checkpoints") + "/ukf-restarted.checkpoint";
  auto& logger = start_logger(kDomain, db_path);
  auto& reference = start_ukf(kDomain, "ukf-reference", "reference");
  auto& first = start_ukf(kDomain, "ukf-restarted", "first");
  auto& acquisition = start("acquisition", "grindid-acquisition",
                            {"--config", test_config("restart_sim.yaml"), "--source", "sim",
                             "--speed", "1", "--wait-readers", "3", "--wait-timeout", "30"},
                            kDomain);

  // About 4 s into the ~11.4 s stream, with at least one checkpoint written.
  ASSERT_TRUE(wait_for_recorded_samples(db_path, 2000, 40s)) << "the stream did not start";
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!std::filesystem::exists(checkpoint) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_TRUE(std::filesystem::exists(checkpoint)) << "no checkpoint written";
  ASSERT_TRUE(acquisition.running()) << "the stream ended before the kill";
  first.send(SIGKILL);
  first.wait(5s);
  std::this_thread::sleep_for(2500ms);
  ASSERT_TRUE(acquisition.running()) << "the stream ended before the restart";
  auto& second = start_ukf(kDomain, "ukf-restarted", "second");

  ASSERT_EQ(acquisition.wait_or_kill(60s), 0);
  ASSERT_EQ(reference.wait_or_kill(30s), 0);
  ASSERT_EQ(second.wait_or_kill(30s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);

  const std::string log = second.log();
  EXPECT_NE(log.find("resumed from checkpoint " + checkpoint + " at seq "), std::string::npos)
      << log;
  const long long resumed_at =
      number_after(log, "resumed from checkpoint " + checkpoint + " at seq ");
  EXPECT_GT(resumed_at, 0);
  EXPECT_LT(resumed_at, static_cast<long long>(expected) - 1);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto sources = store::list_sources(db);
  ASSERT_EQ(sources.size(), 1u);
  EXPECT_EQ(sample_seqs(db, sources[0]).size(), expected);
  const auto restarted = estimates_of(db, "ukf-restarted");
  const auto uninterrupted = estimates_of(db, "ukf-reference");
  EXPECT_EQ(answered_seqs(db, "ukf-reference", sources[0]).size(), expected);
  // An answer to every sample (an estimate, or out of contact a skipped run), from both processes
  // together.
  const auto seqs = answered_seqs(db, "ukf-restarted", sources[0]);
  ASSERT_FALSE(seqs.empty());
  EXPECT_EQ(seqs.front(), 0u);
  EXPECT_EQ(seqs.back(), expected - 1);
  EXPECT_TRUE(contiguous(seqs));

  // The resume is visible: after the checkpointed seq, and counted in the log.
  std::size_t flagged = 0;
  std::uint64_t first_flagged = 0;
  for (const auto& [seq, row] : restarted) {
    if (!(row.flags & estimation::kResumed)) continue;
    if (flagged++ == 0) first_flagged = seq;
  }
  std::cout << "resumed after seq " << resumed_at << "; " << flagged
            << " estimate(s) stored flagged resumed, the first at seq " << first_flagged << " of "
            << expected << "\n";
  const auto final_line = log.find("stream complete");
  if (final_line != std::string::npos) {
    std::cout << "restarted estimator: "
              << log.substr(final_line, log.find('\n', final_line) - final_line) << "\n";
  }
  EXPECT_GT(flagged, 0u) << "no estimate flagged resumed";
  EXPECT_GT(first_flagged, static_cast<std::uint64_t>(resumed_at));
  EXPECT_NE(log.find(" flagged resumed"), std::string::npos) << log;
  EXPECT_EQ(log.find(" 0 flagged resumed"), std::string::npos) << log;

  // The same estimates as the uninterrupted twin (same config, so bit for bit but the flag),
  // hence the same settled values at the end.
  std::size_t differing = 0;
  for (const auto& [seq, row] : restarted) {
    const auto twin = uninterrupted.find(seq);
    if (twin == uninterrupted.end()) continue;
    const bool same = row.stiffness == twin->second.stiffness &&
                      row.damping == twin->second.damping &&
                      row.stiffness_sd == twin->second.stiffness_sd &&
                      row.damping_sd == twin->second.damping_sd &&
                      (row.flags & ~estimation::kResumed) == twin->second.flags;
    if (!same && differing++ < 5) {
      ADD_FAILURE() << "seq " << seq << ": h " << row.stiffness << " vs " << twin->second.stiffness
                    << ", b " << row.damping << " vs " << twin->second.damping;
    }
  }
  EXPECT_EQ(differing, 0u);
  ASSERT_FALSE(restarted.empty());
  const Row& last = restarted.rbegin()->second;
  const Row& twin_last = uninterrupted.rbegin()->second;
  EXPECT_NEAR(last.stiffness, twin_last.stiffness, 1e-9 * twin_last.stiffness);
  EXPECT_NEAR(last.damping, twin_last.damping, 1e-9 * twin_last.damping);
}

// A damaged checkpoint is reported naming the file, the estimator starts fresh, answers the whole
// stream and leaves a valid checkpoint behind.
TEST_F(EstimatorRestartTest, ADamagedCheckpointIsReportedAndTheEstimatorStartsFresh) {
  // See above for the choice of id.
  constexpr int kDomain = 188;
  const auto db_path = scratch("damaged.db");
  const std::string folder = scratch("checkpoints");
  const std::string checkpoint = folder + "/ukf.checkpoint";
  std::filesystem::create_directories(folder);
  std::ofstream(checkpoint) << "grindid-estimator-checkpoint 2\nestimator_id ukf\nsource_id si";
  auto& logger = start_logger(kDomain, db_path);
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml");
  auto& acquisition = start_sim(kDomain, 2);
  ASSERT_EQ(acquisition.wait_or_kill(60s), 0);
  ASSERT_EQ(ukf.wait_or_kill(30s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);

  const std::string log = ukf.log();
  EXPECT_NE(log.find("checkpoint " + checkpoint + ": line 3: the last line has no end"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("starting fresh"), std::string::npos) << log;
  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto seqs = answered_seqs(db, "ukf", "sim-7");
  EXPECT_EQ(seqs.size(), short_sim_samples());
  EXPECT_TRUE(contiguous(seqs));
  for (const auto& [seq, row] : estimates_of(db, "ukf")) {
    ASSERT_FALSE(row.flags & estimation::kResumed) << seq;
  }
  const auto rewritten = checkpoint::read_checkpoint_file(checkpoint);
  ASSERT_TRUE(rewritten.has_value());
  EXPECT_EQ(rewritten->stream.source_id, "sim-7");
  EXPECT_NE(rewritten->stream.epoch, 0u);  // the simulation's epoch
  EXPECT_EQ(rewritten->stream.last_seq, short_sim_samples() - 1);
  EXPECT_EQ(rewritten->stream.received, short_sim_samples());
}

}  // namespace
}  // namespace grindid::pipeline_test
