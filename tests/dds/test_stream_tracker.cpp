#include <gtest/gtest.h>

#include "stream_tracker.hpp"

namespace grindid::estimator {
namespace {

TEST(StreamTracker, FollowsTheFirstSourceAndIgnoresOthers) {
  StreamTracker tracker("");
  EXPECT_TRUE(tracker.accept("sim-1", 0));
  EXPECT_FALSE(tracker.accept("sim-2", 0));
  EXPECT_TRUE(tracker.accept("sim-1", 1));
  EXPECT_EQ(tracker.source_id(), "sim-1");
  EXPECT_EQ(tracker.received(), 2u);
  EXPECT_EQ(tracker.ignored(), 1u);
}

TEST(StreamTracker, NamedSourceOnly) {
  StreamTracker tracker("replay-a");
  EXPECT_FALSE(tracker.accept("sim-1", 0));
  EXPECT_TRUE(tracker.accept("replay-a", 0));
}

TEST(StreamTracker, CountsGaps) {
  StreamTracker tracker("");
  tracker.accept("s", 0);
  tracker.accept("s", 1);
  tracker.accept("s", 5);  // 2, 3, 4 missing
  tracker.accept("s", 6);
  tracker.accept("s", 9);  // 7, 8 missing
  EXPECT_EQ(tracker.missed(), 5u);
  EXPECT_EQ(tracker.received(), 5u);
}

TEST(StreamTracker, JoiningMidStreamIsNoGap) {
  StreamTracker tracker("");
  tracker.accept("s", 700);
  tracker.accept("s", 701);
  EXPECT_EQ(tracker.missed(), 0u);
  EXPECT_EQ(tracker.first_seq(), 700u);
}

TEST(StreamTracker, CompleteOnceFinishedAndTheLastSampleArrived) {
  StreamTracker tracker("");
  tracker.accept("s", 0);
  tracker.accept("s", 1);
  EXPECT_FALSE(tracker.complete());
  tracker.on_finished("s", 3);
  EXPECT_TRUE(tracker.source_finished());
  EXPECT_FALSE(tracker.complete());  // seq 2 still in flight
  tracker.accept("s", 2);
  EXPECT_TRUE(tracker.complete());
}

TEST(StreamTracker, AnotherSourceFinishingDoesNotComplete) {
  StreamTracker tracker("");
  tracker.accept("s", 0);
  tracker.on_finished("other", 1);
  EXPECT_FALSE(tracker.source_finished());
  EXPECT_FALSE(tracker.complete());
}

TEST(StreamTracker, FinishedBeforeAnySampleWaitsForTheSamples) {
  StreamTracker tracker("");
  tracker.on_finished("s", 2);
  EXPECT_FALSE(tracker.complete());
  tracker.accept("s", 0);
  tracker.accept("s", 1);
  EXPECT_TRUE(tracker.complete());
}

}  // namespace
}  // namespace grindid::estimator
