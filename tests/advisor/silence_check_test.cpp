// The silence rule on a clock the test drives: a source that stops without FINISHED is advised
// once after silence_s, a finished one never; one whose acquisition still sends its RUNNING
// status is alive unless that status counts a new input silence; an estimator is advised only
// while its source still publishes past its last estimate, never after the source finished.
#include "grindid/advisor/silence_check.hpp"

#include <gtest/gtest.h>

namespace grindid::advisor {
namespace {

using Clock = SilenceCheck::Clock;
using namespace std::chrono_literals;

const StreamKey kStream{"cell-1", 7};

SampleInput sample(double stamp_s) {
  return SampleInput{kStream, 0, stamp_s, 20.0, 500.0, true};
}
EstimateInput estimate(const std::string& id, double stamp_s) {
  return EstimateInput{id, kStream, 0, stamp_s, {}};
}
SourceStatusInput running(std::uint64_t silences = 0) {
  return SourceStatusInput{kStream, false, silences};
}
const SourceStatusInput kFinished{kStream, true, 0};

// The rule at its defaults, what it advised, and the start of the test's clock.
class SilenceCheckTest : public ::testing::Test {
 protected:
  // At t0 its acquisition's RUNNING status (counting silences so far) and a sample at 1 s.
  void heard_at_t0(std::uint64_t silences = 0) {
    check.on_status(running(silences), t0);
    check.on_sample(sample(1.0), t0);
  }

  SilenceCheck check{SilenceRule{}};
  std::vector<Advisory> out;
  const Clock::time_point t0 = Clock::now();
};

TEST_F(SilenceCheckTest, ASourceThatStopsWithoutFinishingIsAdvisedOnce) {
  check.on_sample(sample(1.0), t0);
  check.check(t0 + 900ms, out);
  EXPECT_TRUE(out.empty());
  check.check(t0 + 1100ms, out);
  check.check(t0 + 2000ms, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].code, "source_silent");
  EXPECT_EQ(out[0].severity, Severity::kAlarm);
  EXPECT_EQ(out[0].stamp_s, 1.0);
  // Heard again, then silent again: a second advisory.
  check.on_sample(sample(5.0), t0 + 3s);
  check.check(t0 + 4500ms, out);
  EXPECT_EQ(out.size(), 2u);
}

TEST_F(SilenceCheckTest, ASourceWhoseAcquisitionStillSendsItsStatusIsAlive) {
  heard_at_t0();
  // The samples stop (the acquisition waits for a slow reader's acknowledgements); its status
  // goes on at about 1 Hz, a little late each time.
  for (int i = 1; i <= 6; ++i) {
    check.on_status(running(), t0 + i * 1100ms);
    check.check(t0 + i * 1100ms + 50ms, out);
  }
  check.check(t0 + 6600ms + 2400ms, out);
  EXPECT_TRUE(out.empty()) << out[0].message;
  // Then its status stops too (the process is gone): silent once status_timeout_s has passed.
  check.check(t0 + 6600ms + 2600ms, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].code, "source_silent");
  EXPECT_NE(out[0].message.find("no status either"), std::string::npos) << out[0].message;
}

TEST_F(SilenceCheckTest, ASourceWithNeitherSamplesNorStatusIsSilentAfterTheStatusTimeout) {
  SilenceRule rule;
  rule.status_timeout_s = 1.5;
  check = SilenceCheck(rule);
  check.on_sample(sample(1.0), t0);
  check.on_status(running(), t0 + 200ms);
  // Both stop: no sample for 1.2 s, but the status is only 1.0 s old.
  check.check(t0 + 1200ms, out);
  EXPECT_TRUE(out.empty()) << out[0].message;
  check.check(t0 + 1800ms, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].code, "source_silent");
  EXPECT_EQ(out[0].stamp_s, 1.0);
}

TEST_F(SilenceCheckTest, AStatusCountingANewInputSilenceMakesTheSourceSilent) {
  // Heard mid-stream: the silences its first status counts happened before.
  heard_at_t0(3);
  check.on_status(running(3), t0 + 1s);
  check.check(t0 + 1500ms, out);
  EXPECT_TRUE(out.empty());
  // The live sensor stalls; the acquisition lives and counts the silence.
  check.on_status(running(4), t0 + 2s);
  check.check(t0 + 2050ms, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].code, "source_silent");
  EXPECT_NE(out[0].message.find("1 input silence(s)"), std::string::npos) << out[0].message;
  // Once per silence, though the status goes on.
  check.on_status(running(4), t0 + 3s);
  check.check(t0 + 3050ms, out);
  EXPECT_EQ(out.size(), 1u);
  // The sensor is back: alive again, and a later stall is a new advisory.
  check.on_sample(sample(4.0), t0 + 4s);
  check.on_status(running(4), t0 + 4s);
  check.check(t0 + 4500ms, out);
  EXPECT_EQ(out.size(), 1u);
  check.on_status(running(5), t0 + 6s);
  check.check(t0 + 6050ms, out);
  EXPECT_EQ(out.size(), 2u);
}

TEST_F(SilenceCheckTest, AFinishedSourceIsNeverSilentWhateverItsStatusSaidBefore) {
  heard_at_t0();
  check.on_status(running(2), t0 + 1s);
  check.on_status(kFinished, t0 + 1500ms);
  check.check(t0 + 1600ms, out);
  check.check(t0 + 5s, out);
  check.check(t0 + 60s, out);
  EXPECT_TRUE(out.empty()) << out[0].message;
}

TEST_F(SilenceCheckTest, AnEstimatorThatEndedWithItsFinishedSourceIsNotSilent) {
  check.on_estimate(estimate("rls", 4.9), t0);
  // The source's last samples taken after the last estimate, then its FINISHED.
  check.on_sample(sample(5.0), t0 + 500ms);
  check.on_status(kFinished, t0 + 500ms);
  check.check(t0 + 1200ms, out);
  EXPECT_TRUE(out.empty());
}

TEST_F(SilenceCheckTest, AnEstimatorIsSilentOnlyWhileItsSourcePublishes) {
  check.on_sample(sample(0.0), t0);
  check.on_estimate(estimate("ukf", 0.0), t0);
  check.on_estimate(estimate("rls", 0.0), t0);
  // The source goes on, rls keeps answering, ukf does not.
  for (int i = 1; i <= 15; ++i) {
    const auto now = t0 + i * 100ms;
    check.on_sample(sample(0.1 * i), now);
    check.on_estimate(estimate("rls", 0.1 * i), now);
    check.check(now, out);
  }
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].code, "estimator_silent");
  EXPECT_EQ(out[0].estimator_id, "ukf");
  // The source stops as well: nothing more about the estimators (the source itself is advised).
  out.clear();
  check.check(t0 + 10s, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].code, "source_silent");
}

}  // namespace
}  // namespace grindid::advisor
