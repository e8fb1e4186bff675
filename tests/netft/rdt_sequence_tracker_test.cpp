#include "grindid/netft/rdt_sequence_tracker.hpp"

#include <gtest/gtest.h>

namespace grindid::netft {
namespace {

using V = SequenceVerdict;

TEST(RdtSequenceTracker, InOrderNumbersAreAllNext) {
  RdtSequenceTracker t;
  for (std::uint32_t s = 10; s < 20; ++s) EXPECT_EQ(t.classify(s), V::kNext);
  EXPECT_EQ(t.counts().next, 10u);
  EXPECT_EQ(t.counts().lost, 0u);
}

TEST(RdtSequenceTracker, GapCountsLostAndALateArrivalTakesItBack) {
  RdtSequenceTracker t;
  EXPECT_EQ(t.classify(1), V::kNext);
  EXPECT_EQ(t.classify(4), V::kNext);
  EXPECT_EQ(t.last_gap(), 2u);
  EXPECT_EQ(t.counts().lost, 2u);
  EXPECT_EQ(t.classify(3), V::kLate);
  EXPECT_EQ(t.counts().lost, 1u);
  EXPECT_EQ(t.counts().late, 1u);
  EXPECT_EQ(t.classify(3), V::kDuplicate);
  EXPECT_EQ(t.classify(4), V::kDuplicate);
  EXPECT_EQ(t.classify(1), V::kDuplicate);
  EXPECT_EQ(t.counts().duplicates, 3u);
}

TEST(RdtSequenceTracker, NumbersBeforeTheFirstOrOutsideTheWindowAreTooOld) {
  RdtSequenceTracker t;
  t.classify(100);
  EXPECT_EQ(t.classify(99), V::kTooOld);
  EXPECT_EQ(t.counts().lost, 0u);
  t.classify(100 + RdtSequenceTracker::kWindow + 5);
  EXPECT_EQ(t.classify(101), V::kTooOld);
}

TEST(RdtSequenceTracker, WrapAroundIsNotAGap) {
  RdtSequenceTracker t;
  t.classify(0xfffffffeu);
  EXPECT_EQ(t.classify(0xffffffffu), V::kNext);
  EXPECT_EQ(t.classify(0u), V::kNext);
  EXPECT_EQ(t.classify(1u), V::kNext);
  EXPECT_EQ(t.counts().lost, 0u);
  EXPECT_EQ(t.classify(0xffffffffu), V::kDuplicate);
}

TEST(RdtSequenceTracker, AHugeJumpClearsTheWindow) {
  RdtSequenceTracker t;
  t.classify(1);
  t.classify(1000);
  EXPECT_EQ(t.counts().lost, 998u);
  EXPECT_EQ(t.classify(999), V::kLate);
  EXPECT_EQ(t.classify(1000), V::kDuplicate);
}

}  // namespace
}  // namespace grindid::netft
