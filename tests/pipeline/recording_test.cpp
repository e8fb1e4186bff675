// (a) every published sample is in the database exactly once, (b) both estimators answered every
// in-contact sample, and a stream recorded twice is stored once with the duplicates counted.
#include <csignal>
#include <sstream>
#include <string>

#include "db_checks.hpp"
#include "grindid/store/queries.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

constexpr const char* kSource = "sim-7";  // short_sim.yaml: seed 7

TEST_F(PipelineTest, FullRunRecordsEverySampleOnceAndEveryEstimate) {
  constexpr int kDomain = 60;
  const auto db_path = scratch("run.db");
  const auto expected = short_sim_samples();
  auto& logger = start_logger(kDomain, db_path);
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml");
  auto& rls = start_estimator(kDomain, "estimator_rls.yaml");
  auto& acquisition = start_sim(kDomain, 3);

  ASSERT_EQ(acquisition.wait_or_kill(60s), 0);
  ASSERT_EQ(ukf.wait_or_kill(30s), 0);
  ASSERT_EQ(rls.wait_or_kill(30s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);
  EXPECT_EQ(number_after(logger.log(), std::string("source ") + kSource + " finished: "),
            static_cast<long long>(expected));

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  EXPECT_EQ(store::integrity_check(db), "ok");
  const auto seqs = sample_seqs(db, kSource);
  ASSERT_EQ(seqs.size(), expected);  // exactly once: the unique key forbids more
  EXPECT_EQ(seqs.front(), 0u);
  EXPECT_TRUE(contiguous(seqs));
  EXPECT_GT(store::count_in_contact_samples(db), 0);

  for (const char* estimator : {"ukf", "rls"}) {
    SCOPED_TRACE(estimator);
    EXPECT_EQ(unanswered_in_contact(db, estimator, kSource), 0);
    const auto answered = answered_seqs(db, estimator, kSource);
    EXPECT_EQ(answered.size(), expected);  // estimators answer every sample
    EXPECT_TRUE(contiguous(answered));
    const auto status = last_status(db, estimator);
    ASSERT_TRUE(status);
    EXPECT_TRUE(status->finished);
    EXPECT_EQ(status->samples_received, expected);
  }
  EXPECT_EQ(store::read_truth(db).size(), 2u);  // one per contact segment

  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  ASSERT_TRUE(runs[0].ended_utc);
  EXPECT_EQ(runs[0].domain_id, kDomain);
  EXPECT_EQ(runs[0].samples_stored, static_cast<std::int64_t>(expected));
  // Out of contact the estimators answer with skipped runs, stored as skip rows: with the
  // estimates they answer every sample, and the run row counts both.
  const auto skips = store::read_skips(db);
  EXPECT_GT(skips.size(), 0u);
  EXPECT_EQ(runs[0].skips_stored, static_cast<std::int64_t>(skips.size()));
  EXPECT_EQ(*runs[0].estimates_stored + store::count_skipped_samples(db),
            static_cast<std::int64_t>(2 * expected));
  EXPECT_LT(*runs[0].estimates_stored, static_cast<std::int64_t>(2 * expected));
  EXPECT_EQ(runs[0].duplicates_ignored, 0);
}

// In real time each sample comes alone, but out of contact the estimator still answers a run of
// them with one skip row (it holds a batch of only a skipped run up to 200 ms for the run to
// grow), not one row per sample; and every sample is still answered.
TEST_F(PipelineTest, InRealTimeASkippedRunIsRecordedAsFewRowsNotOnePerSample) {
  constexpr int kDomain = 70;
  const auto db_path = scratch("realtime.db");
  const auto expected = short_sim_samples();
  auto& logger = start_logger(kDomain, db_path);
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml");
  auto& acquisition = start_sim(kDomain, 2, "1");  // 512 Hz, about 4.7 s

  ASSERT_EQ(acquisition.wait_or_kill(60s), 0);
  ASSERT_EQ(ukf.wait_or_kill(30s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto answered = answered_seqs(db, "ukf", kSource);
  EXPECT_EQ(answered.size(), expected);
  EXPECT_TRUE(contiguous(answered));
  EXPECT_EQ(unanswered_in_contact(db, "ukf", kSource), 0);
  const auto skips = store::read_skips(db);
  const auto skipped = store::covered_samples(skips);
  // The short simulation has about 300 samples out of contact per level, in stretches of 0.2-0.4 s.
  ASSERT_GT(skipped, 200);
  ASSERT_GT(skips.size(), 0u);
  EXPECT_GE(skipped / static_cast<std::int64_t>(skips.size()), 10)
      << skips.size() << " skip rows for " << skipped << " skipped samples";
}

TEST_F(PipelineTest, AStreamRecordedTwiceIsStoredOnceAndTheDuplicatesCounted) {
  constexpr int kDomain = 61;
  const auto db_path = scratch("twice.db");
  const auto expected = short_sim_samples();
  auto& logger = start_logger(kDomain, db_path);
  // The same seed twice: the same source id and seqs.
  for (int pass = 0; pass < 2; ++pass) {
    auto& acquisition = start_sim(kDomain, 1);
    ASSERT_EQ(acquisition.wait_or_kill(60s), 0) << "pass " << pass;
  }
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);
  // The simulation's epoch comes from its config and seed: the same run is the same stream.
  EXPECT_NE(logger.log().find("duplicate ignored in samples: source_id=sim-7 epoch="),
            std::string::npos);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  EXPECT_EQ(store::count_samples(db), static_cast<std::int64_t>(expected));
  EXPECT_EQ(store::list_streams(db).size(), 1u);
  const auto truth_rows = static_cast<std::int64_t>(store::read_truth(db).size());
  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].samples_stored, static_cast<std::int64_t>(expected));
  // The second pass's truth can come before its first sample, while the logger still counts the
  // first pass's participant as the stream's owner: then it is refused as foreign (logged), not
  // counted as a duplicate. Either way it is not stored twice.
  std::int64_t truth_refused = 0;
  std::istringstream lines(logger.log());
  for (std::string line; std::getline(lines, line);) {
    if (line.find("truth of source sim-7") != std::string::npos &&
        line.find("refused (foreign writer)") != std::string::npos) {
      ++truth_refused;
    }
  }
  EXPECT_EQ(runs[0].duplicates_ignored.value_or(-1) + truth_refused,
            static_cast<std::int64_t>(expected) + truth_rows);
  EXPECT_EQ(parse_final_counts(logger.log()).duplicates, runs[0].duplicates_ignored.value_or(-1));
}

}  // namespace
}  // namespace grindid::pipeline_test
