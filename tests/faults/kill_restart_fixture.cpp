#include "kill_restart_fixture.hpp"

#include <csignal>
#include <random>

#include "db_checks.hpp"
#include "grindid/store/queries.hpp"

namespace grindid::faults_test {

using namespace std::chrono_literals;

std::chrono::milliseconds KillRestartTest::kill_moment(std::chrono::milliseconds earliest,
                                                       std::chrono::milliseconds latest) const {
  std::mt19937 random(GetParam().seed);
  // int: the distribution the logger test's documented kill moments were drawn with.
  return std::chrono::milliseconds(std::uniform_int_distribution<int>(
      static_cast<int>(earliest.count()), static_cast<int>(latest.count()))(random));
}

void KillRestartTest::kill(pipeline_test::Process& process) {
  process.send(SIGKILL);
  EXPECT_EQ(process.wait_or_kill(10s), 128 + SIGKILL) << process.name();
}

std::string KillRestartTest::faults_config(const std::string& file) {
  return std::string(GRINDID_FAULTS_CONFIG_DIR) + "/" + file;
}

void KillRestartTest::expect_every_sample_stored_and_answered(
    store::Database& db, const std::string& source, std::uint64_t expected,
    const std::vector<std::string>& estimators) {
  EXPECT_EQ(store::integrity_check(db), "ok");
  const auto samples = pipeline_test::sample_seqs(db, source);
  EXPECT_EQ(samples.size(), expected);
  EXPECT_EQ(store::count_samples(db), static_cast<std::int64_t>(expected));  // each once
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples.front(), 0u);
  EXPECT_TRUE(pipeline_test::contiguous(samples));
  for (const auto& estimator : estimators) {
    SCOPED_TRACE(estimator);
    const auto estimates = pipeline_test::answered_seqs(db, estimator, source);
    EXPECT_EQ(estimates.size(), expected);
    EXPECT_TRUE(pipeline_test::contiguous(estimates));
    EXPECT_EQ(pipeline_test::unanswered_in_contact(db, estimator, source), 0);
  }
  EXPECT_EQ(store::count_answered(db), static_cast<std::int64_t>(expected * estimators.size()));
}

std::string seed_name(const ::testing::TestParamInfo<KillCase>& info) {
  return "seed" + std::to_string(info.param.seed);
}

}  // namespace grindid::faults_test
