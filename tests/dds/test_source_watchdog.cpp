// The source watchdog on a made-up clock: when a source counts as silent and lost, that each
// change is reported once, and that FINISHED, resumption and restarts are told apart.
#include <gtest/gtest.h>

#include "grindid/dds/source_watchdog.hpp"

namespace grindid::dds {
namespace {

using namespace std::chrono_literals;
using Clock = SourceWatchdog::Clock;

class SourceWatchdogTest : public ::testing::Test {
 protected:
  SourceWatchdog watchdog_{SourceWatchdogSettings{800ms, 2500ms}};
  Clock::time_point t0_ = Clock::now();

  // Samples at 512 Hz for `how_long` from `from`.
  void stream(const std::string& source, Clock::time_point from, Clock::duration how_long) {
    for (auto t = from; t <= from + how_long; t += 2ms) watchdog_.on_sample(source, t);
  }
};

TEST_F(SourceWatchdogTest, AStreamingSourceStaysRunningAndReportsNothing) {
  stream("a", t0_, 3s);
  EXPECT_TRUE(watchdog_.check(t0_ + 3s).empty());
  EXPECT_EQ(watchdog_.state("a"), SourceLiveness::kRunning);
  EXPECT_FALSE(watchdog_.state("unknown"));
}

TEST_F(SourceWatchdogTest, ASourceThatStopsIsSilentThenLostEachReportedOnce) {
  stream("a", t0_, 1s);
  const auto last = t0_ + 1s;
  EXPECT_TRUE(watchdog_.check(last + 790ms).empty());
  const auto silent = watchdog_.check(last + 800ms);
  ASSERT_EQ(silent.size(), 1u);
  EXPECT_EQ(silent[0].source_id, "a");
  EXPECT_EQ(silent[0].from, SourceLiveness::kRunning);
  EXPECT_EQ(silent[0].to, SourceLiveness::kSilent);
  EXPECT_EQ(silent[0].quiet_for, 800ms);
  for (auto t = last + 900ms; t < last + 2500ms; t += 100ms) {
    EXPECT_TRUE(watchdog_.check(t).empty()) << "logged once, not per check";
  }
  const auto lost = watchdog_.check(last + 2500ms);
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].from, SourceLiveness::kSilent);
  EXPECT_EQ(lost[0].to, SourceLiveness::kLost);
  EXPECT_TRUE(watchdog_.check(last + 60s).empty());
  EXPECT_EQ(watchdog_.state("a"), SourceLiveness::kLost);
  EXPECT_EQ(*watchdog_.quiet_for("a", last + 3s), 3s);
}

TEST_F(SourceWatchdogTest, AnIdleSourceSendingItsStatusIsSilentButNotLost) {
  stream("idle", t0_, 100ms);
  for (int second = 1; second <= 10; ++second) {
    watchdog_.on_status("idle", false, 51, t0_ + second * 1s);
  }
  const auto changes = watchdog_.check(t0_ + 10s + 900ms);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].to, SourceLiveness::kSilent);
  EXPECT_EQ(changes[0].samples_published, 51u);
  EXPECT_EQ(watchdog_.state("idle"), SourceLiveness::kSilent);
}

TEST_F(SourceWatchdogTest, AResumedSourceIsReportedRunningAgain) {
  stream("a", t0_, 100ms);
  ASSERT_EQ(watchdog_.check(t0_ + 3s).size(), 1u);  // straight to lost
  EXPECT_EQ(watchdog_.state("a"), SourceLiveness::kLost);
  watchdog_.on_sample("a", t0_ + 4s);
  const auto changes = watchdog_.check(t0_ + 4s);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].from, SourceLiveness::kLost);
  EXPECT_EQ(changes[0].to, SourceLiveness::kRunning);
}

TEST_F(SourceWatchdogTest, AFinishedSourceIsNeverSilentOrLost) {
  stream("a", t0_, 1s);
  watchdog_.on_status("a", true, 513, t0_ + 1s);
  EXPECT_TRUE(watchdog_.check(t0_ + 60s).empty());
  EXPECT_EQ(watchdog_.state("a"), SourceLiveness::kFinished);
}

TEST_F(SourceWatchdogTest, ARestartAfterFinishedIsWatchedAgain) {
  stream("a", t0_, 1s);
  watchdog_.on_status("a", true, 513, t0_ + 1s);
  watchdog_.on_status("a", false, 0, t0_ + 10s);
  EXPECT_EQ(watchdog_.state("a"), SourceLiveness::kRunning);
  EXPECT_TRUE(watchdog_.check(t0_ + 10s + 500ms).empty());
  const auto changes = watchdog_.check(t0_ + 10s + 800ms);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].to, SourceLiveness::kSilent);
}

TEST_F(SourceWatchdogTest, SourcesAreJudgedSeparately) {
  stream("a", t0_, 2s);
  stream("b", t0_, 500ms);
  const auto changes = watchdog_.check(t0_ + 2s);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].source_id, "b");
  EXPECT_EQ(watchdog_.state("a"), SourceLiveness::kRunning);
}

TEST(SourceLiveness, HasTheWordsTheDatabaseUses) {
  EXPECT_STREQ(to_string(SourceLiveness::kRunning), "running");
  EXPECT_STREQ(to_string(SourceLiveness::kSilent), "silent");
  EXPECT_STREQ(to_string(SourceLiveness::kLost), "lost");
  EXPECT_STREQ(to_string(SourceLiveness::kFinished), "finished");
}

TEST(SourceLivenessChange, IsDescribedForTheLogs) {
  SourceLivenessChange change;
  change.source_id = "sim-7";
  change.from = SourceLiveness::kSilent;
  change.to = SourceLiveness::kLost;
  change.quiet_for = 2600ms;
  change.samples_published = 1200;
  EXPECT_EQ(describe(change),
            "source sim-7 lost: no sample for 2.6 s, no status either and no FINISHED (1200 "
            "published): its stream is cut off");
  EXPECT_TRUE(is_alarm(change));
  change.to = SourceLiveness::kRunning;
  EXPECT_EQ(describe(change), "source sim-7 running again after 2.6 s without samples");
  EXPECT_FALSE(is_alarm(change));
}

TEST(SourceWatchdogDefaults, NoticeWithinOneSecondAndOutlastTwoStatusPeriods) {
  const SourceWatchdogSettings defaults;
  EXPECT_LE(defaults.silent_after + 100ms, 1s);  // + one check period of the services
  EXPECT_GT(defaults.lost_after, 2s);
}

}  // namespace
}  // namespace grindid::dds
