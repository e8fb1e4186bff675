// The hold of a new epoch that arrives while the current stream's writer is still matched
// (held_epoch.hpp): one epoch, in order, bounded and counted; and which samples the tracker says
// await their epoch's start.
#include <gtest/gtest.h>

#include "held_epoch.hpp"
#include "stream_tracker.hpp"

namespace grindid::estimator {
namespace {

constexpr std::uint64_t kEpoch = 1766250000123456;

dds::ContactSampleMsg sample(const std::string& source, std::uint64_t epoch, std::uint64_t seq) {
  dds::ContactSampleMsg s;
  s.source_id(source);
  s.epoch(epoch);
  s.seq(seq);
  return s;
}

dds::WriterId writer(std::uint8_t participant) {
  dds::WriterId id{};
  id.fill(participant);
  return id;
}

TEST(HeldEpoch, HoldsOneEpochInOrderAndCountsWhatDoesNotFit) {
  HeldEpoch held(3);
  EXPECT_TRUE(held.empty());
  ASSERT_TRUE(held.hold(sample("s", kEpoch + 1, 0), writer(2), false));
  ASSERT_TRUE(held.hold(sample("s", kEpoch + 1, 1), writer(2), true));
  // Another epoch, or another source, is not held (and not counted as dropped).
  EXPECT_FALSE(held.hold(sample("s", kEpoch + 2, 0), writer(3), false));
  EXPECT_FALSE(held.hold(sample("t", kEpoch + 1, 0), writer(2), false));
  EXPECT_EQ(held.dropped(), 0u);
  ASSERT_TRUE(held.hold(sample("s", kEpoch + 1, 2), writer(2), false));
  EXPECT_FALSE(held.hold(sample("s", kEpoch + 1, 3), writer(2), false));
  EXPECT_EQ(held.dropped(), 1u);
  EXPECT_EQ(held.source_id(), "s");
  EXPECT_EQ(held.epoch(), kEpoch + 1);
  EXPECT_EQ(held.writer(), writer(2));

  const auto released = held.release();
  EXPECT_TRUE(held.empty());
  ASSERT_EQ(released.size(), 3u);
  for (std::uint64_t i = 0; i < 3; ++i) EXPECT_EQ(released[i].sample.seq(), i);
  EXPECT_TRUE(released[1].from_history);
  // Empty again: the next epoch may be held.
  EXPECT_TRUE(held.hold(sample("s", kEpoch + 2, 0), writer(3), false));
}

TEST(HeldEpoch, TheTrackerSaysWhichSamplesAwaitTheirEpochsStart) {
  StreamTracker tracker("");
  EXPECT_FALSE(tracker.awaits_start("s", kEpoch)) << "nothing followed yet";
  const dds::StreamOrigins::StillMatched alive = [](const dds::WriterId&) { return true; };
  ASSERT_TRUE(tracker.accept("s", kEpoch, 0, writer(1), alive));
  EXPECT_FALSE(tracker.awaits_start("s", kEpoch)) << "the current epoch";
  EXPECT_FALSE(tracker.awaits_start("t", kEpoch + 1)) << "another source";
  // A restarted source (participant 2) while the first one's writer is still matched.
  EXPECT_FALSE(tracker.starts_new_epoch("s", kEpoch + 1, writer(2), alive));
  EXPECT_TRUE(tracker.awaits_start("s", kEpoch + 1));
  tracker.start_epoch(kEpoch + 1);
  EXPECT_FALSE(tracker.awaits_start("s", kEpoch)) << "an ended epoch";
}

}  // namespace
}  // namespace grindid::estimator
