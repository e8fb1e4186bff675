// The silence rule on a clock the test drives: a source that stops without FINISHED is advised
// once after silence_s, a finished one never; an estimator is advised only while its source
// still publishes past its last estimate, never after the source finished.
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

TEST(SilenceCheck, ASourceThatStopsWithoutFinishingIsAdvisedOnce) {
  SilenceCheck check(SilenceRule{});
  std::vector<Advisory> out;
  const auto t0 = Clock::now();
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

TEST(SilenceCheck, AFinishedSourceIsNotSilent) {
  SilenceCheck check(SilenceRule{});
  std::vector<Advisory> out;
  const auto t0 = Clock::now();
  check.on_sample(sample(1.0), t0);
  check.on_finished(kStream);
  check.check(t0 + 5s, out);
  EXPECT_TRUE(out.empty());
}

TEST(SilenceCheck, AnEstimatorThatEndedWithItsFinishedSourceIsNotSilent) {
  SilenceCheck check(SilenceRule{});
  std::vector<Advisory> out;
  const auto t0 = Clock::now();
  check.on_estimate(estimate("rls", 4.9), t0);
  // The source's last samples taken after the last estimate, then its FINISHED.
  check.on_sample(sample(5.0), t0 + 500ms);
  check.on_finished(kStream);
  check.check(t0 + 1200ms, out);
  EXPECT_TRUE(out.empty());
}

TEST(SilenceCheck, AnEstimatorIsSilentOnlyWhileItsSourcePublishes) {
  SilenceCheck check(SilenceRule{});
  std::vector<Advisory> out;
  const auto t0 = Clock::now();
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
