#include "input_aligner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace grindid::acquisition {
namespace {

using namespace std::chrono_literals;

InputRecord force_record(double t, double force, LiveClock::time_point arrival) {
  InputRecord r;
  r.time_s = t;
  r.utc_s = 1.8e9 + t;
  r.arrival = arrival;
  r.force_n = force;
  r.in_contact = force > 0.5;
  return r;
}

InputRecord motion_record(double x, double v, LiveClock::time_point arrival) {
  InputRecord r;
  r.time_s = 123.0;  // the secondary's own clock plays no part
  r.arrival = arrival;
  r.penetration_m = x;
  r.velocity_mps = v;
  r.power_w = 1500.0;
  return r;
}

TEST(InputAligner, AloneThePrimaryIsPublishedAsIsWithItsClock) {
  InputAligner aligner({}, 0);
  const auto t0 = LiveClock::now();
  const auto s = aligner.primary(force_record(0.25, 12.5, t0));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->time_s, 0.25);
  EXPECT_EQ(s->utc_s, 1.8e9 + 0.25);
  EXPECT_EQ(s->force_n, 12.5);
  EXPECT_TRUE(std::isnan(s->penetration_m));
  EXPECT_TRUE(std::isnan(s->velocity_mps));
  EXPECT_TRUE(s->in_contact);
  EXPECT_EQ(aligner.counters().bad_input(), 0u);
}

TEST(InputAligner, FreshMotionIsTakenAndStaleMotionIsDroppedAndCounted) {
  AlignerConfig config;
  config.max_staleness_s = 0.01;
  InputAligner aligner(config, 1);
  const auto t0 = LiveClock::now();
  aligner.secondary(0, motion_record(1.0e-3, -0.02, t0));
  auto s = aligner.primary(force_record(0.001, 20.0, t0 + 5ms));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->penetration_m, 1.0e-3);
  EXPECT_EQ(s->velocity_mps, -0.02);
  EXPECT_EQ(s->power_w, 1500.0);
  EXPECT_TRUE(s->in_contact);
  s = aligner.primary(force_record(0.002, 20.0, t0 + 20ms));  // motion now 20 ms old
  ASSERT_TRUE(s);
  EXPECT_TRUE(std::isnan(s->penetration_m));
  EXPECT_TRUE(std::isnan(s->velocity_mps));
  EXPECT_EQ(s->force_n, 20.0);
  EXPECT_EQ(aligner.counters().stale, 1u);
}

TEST(InputAligner, HoldPolicyPublishesNothingWithoutFreshMotion) {
  AlignerConfig config;
  config.on_stale = AlignerConfig::OnStale::kHoldBack;
  InputAligner aligner(config, 1);
  const auto t0 = LiveClock::now();
  EXPECT_FALSE(aligner.primary(force_record(0.001, 20.0, t0)));  // no motion yet
  aligner.secondary(0, motion_record(2.0e-3, 0.0, t0));
  EXPECT_TRUE(aligner.primary(force_record(0.002, 20.0, t0 + 1ms)));
  EXPECT_EQ(aligner.counters().stale, 1u);
}

TEST(InputAligner, NonFiniteOrBackwardSamplesAreNeverPublished) {
  InputAligner aligner({}, 0);
  const auto t0 = LiveClock::now();
  EXPECT_FALSE(aligner.primary(force_record(0.1, std::nan(""), t0)));
  EXPECT_FALSE(aligner.primary(force_record(INFINITY, 1.0, t0)));
  EXPECT_TRUE(aligner.primary(force_record(0.2, 1.0, t0)));
  EXPECT_FALSE(aligner.primary(force_record(0.2, 1.0, t0)));  // not after
  EXPECT_FALSE(aligner.primary(force_record(0.1, 1.0, t0)));  // backwards
  EXPECT_TRUE(aligner.primary(force_record(0.3, 1.0, t0)));
  EXPECT_EQ(aligner.counters().malformed, 2u);
  EXPECT_EQ(aligner.counters().time_backwards, 2u);
}

TEST(InputAligner, ContactNeedsPenetrationWhenMotionIsKnown) {
  InputAligner aligner({}, 1);
  const auto t0 = LiveClock::now();
  aligner.secondary(0, motion_record(0.0, 0.0, t0));
  const auto s = aligner.primary(force_record(0.1, 30.0, t0));
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->in_contact);
}

}  // namespace
}  // namespace grindid::acquisition
