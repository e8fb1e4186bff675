#include "grindid/analysis/settled.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace grindid::analysis {
namespace {

SeriesPoint point(double t, bool contact, double h, double b = 0.0, double n = 1.0,
                  double power = 500.0) {
  SeriesPoint p;
  p.time_s = t;
  p.power_w = power;
  p.in_contact = contact;
  p.estimate.stiffness = h;
  p.estimate.damping = b;
  p.estimate.exponent = n;
  p.estimate.flags = estimation::kUpdated;
  return p;
}

TEST(Settled, SegmentsAreMaximalContactRuns) {
  std::vector<SeriesPoint> series;
  // off, 10 on (h = 1..10), off, off, 5 on at 1500 W (h = 100..104), trailing on-run of 2.
  series.push_back(point(0, false, 0));
  for (int i = 1; i <= 10; ++i) series.push_back(point(i, true, i, 2.0 * i));
  series.push_back(point(11, false, 0));
  series.push_back(point(12, false, 0));
  for (int i = 0; i < 5; ++i) series.push_back(point(13 + i, true, 100 + i, 0, 1.5, 1500.0));
  series.push_back(point(18, false, 0));
  series.push_back(point(19, true, 7));
  series.push_back(point(20, true, 9));

  const auto segments = settled_by_segment(series, 0.2);
  ASSERT_EQ(segments.size(), 3u);

  // First: 10 points, last 20 % = h 9, 10.
  EXPECT_EQ(segments[0].segment, 0);
  EXPECT_EQ(segments[0].samples, 10u);
  EXPECT_EQ(segments[0].settled_samples, 2u);
  EXPECT_DOUBLE_EQ(segments[0].t_begin, 1.0);
  EXPECT_DOUBLE_EQ(segments[0].t_end, 10.0);
  EXPECT_DOUBLE_EQ(segments[0].stiffness_mean, 9.5);
  EXPECT_DOUBLE_EQ(segments[0].stiffness_sd, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(segments[0].damping_mean, 19.0);
  EXPECT_DOUBLE_EQ(segments[0].exponent_mean, 1.0);
  EXPECT_DOUBLE_EQ(segments[0].exponent_sd, 0.0);
  EXPECT_DOUBLE_EQ(segments[0].power_w, 500.0);

  // Second: 5 points, ceil(0.2 * 5) = 1 -> the last (104).
  EXPECT_EQ(segments[1].samples, 5u);
  EXPECT_EQ(segments[1].settled_samples, 1u);
  EXPECT_DOUBLE_EQ(segments[1].stiffness_mean, 104.0);
  EXPECT_DOUBLE_EQ(segments[1].stiffness_sd, 0.0);
  EXPECT_DOUBLE_EQ(segments[1].exponent_mean, 1.5);
  EXPECT_DOUBLE_EQ(segments[1].power_w, 1500.0);

  // Third is still open at the end of the data: closed by finish().
  EXPECT_EQ(segments[2].samples, 2u);
  EXPECT_DOUBLE_EQ(segments[2].stiffness_mean, 9.0);
}

TEST(Settled, WindowIsTheCeilingOfTheFractionAndAtLeastOnePoint) {
  EXPECT_EQ(settled_window(100, 0.2), 20u);
  EXPECT_EQ(settled_window(101, 0.2), 21u);
  EXPECT_EQ(settled_window(3, 0.2), 1u);
  EXPECT_EQ(settled_window(10, 1.0), 10u);
  EXPECT_EQ(settled_window(0, 0.2), 0u);
}

TEST(Settled, FractionIsConfigurable) {
  std::vector<SeriesPoint> series;
  for (int i = 1; i <= 10; ++i) series.push_back(point(i, true, i));
  const auto half = settled_by_segment(series, 0.5);
  ASSERT_EQ(half.size(), 1u);
  EXPECT_EQ(half[0].settled_samples, 5u);
  EXPECT_DOUBLE_EQ(half[0].stiffness_mean, 8.0);  // 6..10
  const auto all = settled_by_segment(series, 1.0);
  EXPECT_DOUBLE_EQ(all[0].stiffness_mean, 5.5);
  EXPECT_THROW(settled_by_segment(series, 0.0), std::invalid_argument);
  EXPECT_THROW(settled_by_segment(series, 1.5), std::invalid_argument);
}

TEST(Settled, NoContactMeansNoSegments) {
  std::vector<SeriesPoint> series = {point(0, false, 1), point(1, false, 2)};
  EXPECT_TRUE(settled_by_segment(series).empty());
  EXPECT_TRUE(settled_by_segment({}).empty());
}

TEST(Settled, StreamingTrackerMatchesBatch) {
  std::vector<SeriesPoint> series;
  for (int i = 0; i < 200; ++i) series.push_back(point(i, (i / 50) % 2 == 1, std::sin(i)));
  SettledTracker tracker(0.2);
  for (const auto& p : series) tracker.add(p);
  tracker.finish();
  const auto batch = settled_by_segment(series, 0.2);
  ASSERT_EQ(tracker.segments().size(), batch.size());
  ASSERT_EQ(batch.size(), 2u);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_DOUBLE_EQ(tracker.segments()[i].stiffness_mean, batch[i].stiffness_mean);
    EXPECT_EQ(tracker.segments()[i].samples, 50u);
  }
}

TEST(Settled, ACleanUpdateIsUpdatedWithoutAlarmWeightReopenOrRepair) {
  using namespace estimation;
  EXPECT_TRUE(clean_update(kUpdated));
  EXPECT_FALSE(clean_update(0));
  EXPECT_FALSE(clean_update(kRejectedGate));
  EXPECT_FALSE(clean_update(kSkippedNoContact));
  for (std::uint32_t flag :
       {kNisHigh, kCorrelated, kDownweighted, kReopened, kCovarianceRepaired}) {
    EXPECT_FALSE(clean_update(kUpdated | flag)) << describe_flags(flag);
  }
}

// The lift-off: the segment's last estimates carry alarms, rejections or skips.
std::vector<SeriesPoint> segment_ending_in(std::uint32_t tail_flags, int tail, int points = 100) {
  std::vector<SeriesPoint> series;
  for (int i = 0; i < points; ++i) {
    SeriesPoint p = point(0.1 * i, true, 1000.0 + i);
    if (i >= points - tail) p.estimate.flags = tail_flags;
    series.push_back(p);
  }
  return series;
}

TEST(Settled, TheWindowEndsAtTheLastCleanUpdateBeforeTheLiftOff) {
  const std::uint32_t lift_off[] = {estimation::kUpdated | estimation::kNisHigh,
                                    estimation::kRejectedGate, estimation::kSkippedNoContact,
                                    estimation::kUpdated | estimation::kCorrelated};
  for (std::uint32_t flags : lift_off) {
    const auto segments = settled_by_segment(segment_ending_in(flags, 7), 0.05, 1.0);
    ASSERT_EQ(segments.size(), 1u);
    EXPECT_EQ(segments[0].samples, 100u);
    EXPECT_EQ(segments[0].settled_samples, 5u);
    EXPECT_EQ(segments[0].status, SettledStatus::kComplete);
    EXPECT_DOUBLE_EQ(segments[0].stiffness_mean, 1090.0);  // points 88..92
  }
  // Without suspect points the window reaches the end.
  EXPECT_DOUBLE_EQ(
      settled_by_segment(segment_ending_in(estimation::kUpdated, 7), 0.05, 1.0)[0].stiffness_mean,
      1097.0);
}

TEST(Settled, TheTrimIsBoundedInTimeAndByTheSegmentsMiddle) {
  const std::uint32_t alarm = estimation::kUpdated | estimation::kNisHigh;
  // 30 suspect points (3 s) but at most 1 s cut: the window ends at t = 8.9 s (point 89).
  auto segments = settled_by_segment(segment_ending_in(alarm, 30), 0.05, 1.0);
  EXPECT_DOUBLE_EQ(segments[0].stiffness_mean, 1087.0);  // points 85..89
  // An alarm raised all along: the window still ends at the first point past the middle
  // (t = 4.95 s): point 50.
  segments = settled_by_segment(segment_ending_in(alarm, 100), 0.05, 100.0);
  EXPECT_DOUBLE_EQ(segments[0].stiffness_mean, 1048.0);  // points 46..50
  // No trim allowed: the end as before.
  segments = settled_by_segment(segment_ending_in(alarm, 30), 0.05, 0.0);
  EXPECT_DOUBLE_EQ(segments[0].stiffness_mean, 1097.0);
  EXPECT_THROW(SettledTracker(0.05, -1.0), std::invalid_argument);
}

TEST(Settled, AMissingEstimateEndsTheTrim) {
  auto series = segment_ending_in(estimation::kUpdated | estimation::kNisHigh, 7);
  series[96].has_estimate = false;
  const auto segments = settled_by_segment(series, 0.05, 1.0);
  EXPECT_EQ(segments[0].status, SettledStatus::kIncomplete);  // the window holds point 96
  EXPECT_EQ(segments[0].settled_samples, 5u);
  EXPECT_EQ(segments[0].settled_estimates, 4u);
}

TEST(SettledStatus, TheRule) {
  EXPECT_EQ(settled_status(20, 20, 100), SettledStatus::kComplete);
  EXPECT_EQ(settled_status(20, 19, 100), SettledStatus::kIncomplete);
  EXPECT_EQ(settled_status(20, 0, 100), SettledStatus::kIncomplete);
  EXPECT_EQ(settled_status(20, 20, 0), SettledStatus::kNoUpdates);
  EXPECT_STREQ(to_string(SettledStatus::kIncomplete), "incomplete");
}

TEST(Settled, AnEstimatorThatAnsweredHalfTheSegmentHasNoSettledValue) {
  std::vector<SeriesPoint> series;
  for (int i = 0; i < 100; ++i) {
    SeriesPoint p = point(i, true, 1000.0 + i);
    p.has_estimate = i < 50;  // stopped answering half-way through the segment
    series.push_back(p);
  }
  const auto segments = settled_by_segment(series, 0.2);
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(segments[0].samples, 100u);  // the segment is the samples', not the estimator's
  EXPECT_EQ(segments[0].settled_samples, 20u);
  EXPECT_EQ(segments[0].settled_estimates, 0u);
  EXPECT_EQ(segments[0].status, SettledStatus::kIncomplete);
  EXPECT_FALSE(segments[0].complete());
  EXPECT_TRUE(std::isnan(segments[0].stiffness_mean));
  EXPECT_TRUE(std::isnan(segments[0].damping_mean));

  // One estimate missing at the very end is enough.
  for (auto& p : series) p.has_estimate = true;
  series.back().has_estimate = false;
  EXPECT_EQ(settled_by_segment(series, 0.2)[0].status, SettledStatus::kIncomplete);
  series.back().has_estimate = true;
  const auto whole = settled_by_segment(series, 0.2);
  EXPECT_EQ(whole[0].status, SettledStatus::kComplete);
  EXPECT_DOUBLE_EQ(whole[0].stiffness_mean, 1089.5);  // 1080..1099
}

TEST(Settled, ASegmentWithoutUpdatesHasNoSettledValue) {
  std::vector<SeriesPoint> series;
  for (int i = 0; i < 30; ++i) {
    SeriesPoint p = point(i, true, 500.0);
    p.estimate.flags = estimation::kRejectedGate;  // answered, but never fused a measurement
    series.push_back(p);
  }
  auto segments = settled_by_segment(series, 0.2);
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(segments[0].updates, 0u);
  EXPECT_EQ(segments[0].status, SettledStatus::kNoUpdates);
  EXPECT_TRUE(std::isnan(segments[0].stiffness_mean));
  series[3].estimate.flags = estimation::kUpdated;
  segments = settled_by_segment(series, 0.2);
  EXPECT_EQ(segments[0].status, SettledStatus::kComplete);
  EXPECT_DOUBLE_EQ(segments[0].stiffness_mean, 500.0);
}

}  // namespace
}  // namespace grindid::analysis
