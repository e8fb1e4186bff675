#include <gtest/gtest.h>

#include <cmath>

#include "resume_decision.hpp"
#include "stream_tracker.hpp"

namespace grindid::estimator {
namespace {

constexpr std::uint64_t kEpoch = 1766250000123456;

// A writer of participant p (entity e); the source's own is participant 1.
dds::WriterId writer_of(std::uint8_t participant, std::uint8_t entity = 3) {
  dds::WriterId id{};
  id.fill(participant);
  id[15] = entity;
  return id;
}
const dds::WriterId kSource = writer_of(1);
const dds::WriterId kForger = writer_of(9);
const dds::StreamOrigins::StillMatched kBothAlive = [](const dds::WriterId&) { return true; };

TEST(StreamTracker, AForgedFinishedNeitherEndsNorCompletesTheStream) {
  StreamTracker tracker("");
  for (std::uint64_t seq = 0; seq < 200; ++seq) {
    ASSERT_TRUE(tracker.accept("s", kEpoch, seq, kSource, kBothAlive));
  }
  // Another participant: refused even with a plausible total.
  tracker.on_finished("s", kEpoch, 200, dds::participant_of(kForger));
  EXPECT_FALSE(tracker.source_finished());
  EXPECT_FALSE(tracker.complete());
  // The source's own participant, but fewer samples than it already delivered: refused.
  tracker.on_finished("s", kEpoch, 100, dds::participant_of(kSource));
  EXPECT_FALSE(tracker.source_finished());
  EXPECT_EQ(tracker.refused(), 2u);
  // The real one.
  tracker.on_finished("s", kEpoch, 201, dds::participant_of(writer_of(1, 7)));
  EXPECT_TRUE(tracker.source_finished());
  EXPECT_TRUE(tracker.accept("s", kEpoch, 200, kSource, kBothAlive));
  EXPECT_TRUE(tracker.complete());
}

TEST(StreamTracker, AForgedFinishedHeardBeforeTheSamplesDoesNotStandInForTheRealOne) {
  StreamTracker tracker("");
  tracker.on_finished("s", kEpoch, 1, dds::participant_of(kForger));
  ASSERT_TRUE(tracker.accept("s", kEpoch, 0, kSource, kBothAlive));
  EXPECT_FALSE(tracker.complete()) << "the forger's total of 1 ended the stream at seq 0";
  tracker.on_finished("s", kEpoch, 2, dds::participant_of(kSource));
  ASSERT_TRUE(tracker.accept("s", kEpoch, 1, kSource, kBothAlive));
  EXPECT_TRUE(tracker.complete());
}

TEST(StreamTracker, SamplesOfTheStreamFromAnotherParticipantAreRefused) {
  StreamTracker tracker("");
  ASSERT_TRUE(tracker.accept("s", kEpoch, 0, kSource, kBothAlive));
  EXPECT_FALSE(tracker.accept("s", kEpoch, 1, kForger, kBothAlive));
  EXPECT_TRUE(tracker.accept("s", kEpoch, 1, kSource, kBothAlive));
  EXPECT_EQ(tracker.received(), 2u);
  EXPECT_EQ(tracker.refused(), 1u);
  EXPECT_EQ(tracker.missed(), 0u);
}

TEST(StreamTracker, ANewEpochCountsOnlyOnceTheStreamsWriterIsGone) {
  StreamTracker tracker("");
  bool source_alive = true;
  const dds::StreamOrigins::StillMatched matched = [&](const dds::WriterId& w) {
    return w == kSource ? source_alive : true;
  };
  ASSERT_TRUE(tracker.accept("s", kEpoch, 0, kSource, matched));
  // Another participant starts an epoch while the source still publishes: not the source.
  EXPECT_FALSE(tracker.starts_new_epoch("s", kEpoch + 1, kForger, matched));
  EXPECT_FALSE(tracker.accept("s", kEpoch + 1, 0, kForger, matched));
  // The source itself starting a new epoch (a restart within one participant) is.
  EXPECT_TRUE(tracker.starts_new_epoch("s", kEpoch + 1, kSource, matched));
  // The source died (its writer unmatched): a restarted source is another participant.
  source_alive = false;
  const dds::WriterId restarted = writer_of(2);
  ASSERT_TRUE(tracker.starts_new_epoch("s", kEpoch + 1, restarted, matched));
  tracker.start_epoch(kEpoch + 1);
  EXPECT_TRUE(tracker.accept("s", kEpoch + 1, 0, restarted, matched));
  EXPECT_EQ(tracker.epoch(), kEpoch + 1);
}

TEST(StreamTracker, SeqsNoStreamHasAreRefusedAndCountNoGap) {
  StreamTracker tracker("");
  ASSERT_TRUE(tracker.accept("s", kEpoch, 0, kSource, kBothAlive));
  EXPECT_FALSE(tracker.accept("s", kEpoch, UINT64_MAX, kSource, kBothAlive));
  EXPECT_FALSE(tracker.accept("s", kEpoch, 1 + dds::kMaxSeqJump + 1, kSource, kBothAlive));
  EXPECT_EQ(tracker.missed(), 0u) << "a forged seq must not count billions of missing samples";
  EXPECT_TRUE(tracker.accept("s", kEpoch, 1, kSource, kBothAlive));
  EXPECT_EQ(tracker.refused(), 2u);
}

TEST(StreamTracker, FollowsTheFirstSourceAndIgnoresOthers) {
  StreamTracker tracker("");
  EXPECT_TRUE(tracker.accept("sim-1", kEpoch, 0));
  EXPECT_FALSE(tracker.accept("sim-2", kEpoch, 0));
  EXPECT_TRUE(tracker.accept("sim-1", kEpoch, 1));
  EXPECT_EQ(tracker.source_id(), "sim-1");
  EXPECT_EQ(tracker.received(), 2u);
  EXPECT_EQ(tracker.ignored(), 1u);
}

TEST(StreamTracker, NamedSourceOnly) {
  StreamTracker tracker("replay-a");
  EXPECT_FALSE(tracker.accept("sim-1", kEpoch, 0));
  EXPECT_TRUE(tracker.accept("replay-a", kEpoch, 0));
}

TEST(StreamTracker, CountsGaps) {
  StreamTracker tracker("");
  tracker.accept("s", kEpoch, 0);
  tracker.accept("s", kEpoch, 1);
  tracker.accept("s", kEpoch, 5);  // 2, 3, 4 missing
  tracker.accept("s", kEpoch, 6);
  tracker.accept("s", kEpoch, 9);  // 7, 8 missing
  EXPECT_EQ(tracker.missed(), 5u);
  EXPECT_EQ(tracker.received(), 5u);
}

TEST(StreamTracker, JoiningMidStreamIsNoGap) {
  StreamTracker tracker("");
  tracker.accept("s", kEpoch, 700);
  tracker.accept("s", kEpoch, 701);
  EXPECT_EQ(tracker.missed(), 0u);
  EXPECT_EQ(tracker.first_seq(), 700u);
}

TEST(StreamTracker, CompleteOnceFinishedAndTheLastSampleArrived) {
  StreamTracker tracker("");
  tracker.accept("s", kEpoch, 0);
  tracker.accept("s", kEpoch, 1);
  EXPECT_FALSE(tracker.complete());
  tracker.on_finished("s", kEpoch, 3);
  EXPECT_TRUE(tracker.source_finished());
  EXPECT_FALSE(tracker.complete());  // seq 2 still in flight
  tracker.accept("s", kEpoch, 2);
  EXPECT_TRUE(tracker.complete());
}

TEST(StreamTracker, AnotherSourceFinishingDoesNotComplete) {
  StreamTracker tracker("");
  tracker.accept("s", kEpoch, 0);
  tracker.on_finished("other", kEpoch, 1);
  EXPECT_FALSE(tracker.source_finished());
  EXPECT_FALSE(tracker.complete());
}

TEST(StreamTracker, FinishedBeforeAnySampleWaitsForTheSamples) {
  StreamTracker tracker("");
  tracker.on_finished("s", kEpoch, 2);
  EXPECT_FALSE(tracker.complete());
  tracker.accept("s", kEpoch, 0);
  tracker.accept("s", kEpoch, 1);
  EXPECT_TRUE(tracker.complete());
}

checkpoint::StreamPosition checkpointed(std::uint64_t last_seq, double last_utc_s = 1000.0) {
  checkpoint::StreamPosition p;
  p.source_id = "s";
  p.epoch = kEpoch;
  p.first_seq = 10;
  p.last_seq = last_seq;
  p.last_utc_s = last_utc_s;
  p.received = last_seq - 10 + 1 - 2;
  p.missed = 2;
  return p;
}

TEST(StreamTracker, AResumedStreamSkipsTheAnsweredSeqsWithoutCountingThemMissed) {
  StreamTracker tracker("");
  tracker.resume(checkpointed(99));
  for (std::uint64_t seq = 0; seq <= 99; ++seq) EXPECT_FALSE(tracker.accept("s", kEpoch, seq));
  EXPECT_EQ(tracker.already_answered(), 100u);
  EXPECT_TRUE(tracker.accept("s", kEpoch, 100));
  EXPECT_TRUE(tracker.accept("s", kEpoch, 101));
  EXPECT_EQ(tracker.missed(), 2u);     // the checkpointed count, nothing new
  EXPECT_EQ(tracker.received(), 90u);  // 88 before the restart and 2 after
  EXPECT_EQ(tracker.first_seq(), 10u);
  EXPECT_EQ(tracker.source_id(), "s");
  const auto p = tracker.position();
  EXPECT_EQ(p.last_seq, 101u);
  EXPECT_EQ(p.received, 90u);
  tracker.on_finished("s", kEpoch, 102);
  EXPECT_TRUE(tracker.complete());
}

TEST(StreamTracker, AResumedStreamCountsTheSamplesLostWhileDownAsMissed) {
  StreamTracker tracker("");
  tracker.resume(checkpointed(99));
  EXPECT_TRUE(tracker.accept("s", kEpoch, 105));
  EXPECT_EQ(tracker.missed(), 2u + 5u);
}

TEST(ResumeDecision, ResumesTheSameStreamAfterOrBeforeTheCheckpointedSeq) {
  EXPECT_TRUE(decide_resume(checkpointed(99), "s", kEpoch, 100, 1001.0).resume);
  EXPECT_TRUE(decide_resume(checkpointed(99), "s", kEpoch, 150, 1001.0).resume);  // an outage
  EXPECT_TRUE(decide_resume(checkpointed(99), "s", kEpoch, 0, 990.0).resume);     // the history
  EXPECT_TRUE(decide_resume(checkpointed(99), "s", kEpoch, 99, 1000.0).resume);
  EXPECT_TRUE(decide_resume(checkpointed(99), "s", kEpoch, 5, std::nan("")).resume);
  EXPECT_TRUE(decide_resume(checkpointed(99, std::nan("")), "s", kEpoch, 5, 2000.0).resume);
}

TEST(ResumeDecision, StartsFreshOnAnotherSourceOrANewStream) {
  const auto other = decide_resume(checkpointed(99), "t", kEpoch, 100, 1001.0);
  EXPECT_FALSE(other.resume);
  EXPECT_NE(other.reason.find("of source s, the stream is t"), std::string::npos) << other.reason;
  const auto restarted = decide_resume(checkpointed(99), "s", kEpoch, 0, 1001.0);
  EXPECT_FALSE(restarted.resume);
  EXPECT_NE(restarted.reason.find("restarted"), std::string::npos) << restarted.reason;
  const auto far = decide_resume(checkpointed(99), "s", kEpoch, 100 + kMaxResumeGap, 1001.0);
  EXPECT_FALSE(far.resume);
  EXPECT_NE(far.reason.find("another stream"), std::string::npos) << far.reason;
}

TEST(StreamTracker, ANewEpochOfTheSourceIsANewStreamWithItsOwnCountsAndFinish) {
  StreamTracker tracker("");
  EXPECT_FALSE(tracker.starts_new_epoch("s", kEpoch));  // the first epoch is no change
  for (std::uint64_t seq = 0; seq < 3; ++seq) EXPECT_TRUE(tracker.accept("s", kEpoch, seq));
  tracker.on_finished("s", kEpoch, 3);
  EXPECT_TRUE(tracker.complete());
  EXPECT_FALSE(tracker.starts_new_epoch("s", kEpoch));
  EXPECT_FALSE(tracker.starts_new_epoch("other", kEpoch + 1));  // another source is ignored
  // The source restarted: seq 0 again, under a new epoch.
  ASSERT_TRUE(tracker.starts_new_epoch("s", kEpoch + 1));
  tracker.start_epoch(kEpoch + 1);
  EXPECT_EQ(tracker.epoch(), kEpoch + 1);
  EXPECT_EQ(tracker.received(), 0u);
  EXPECT_FALSE(tracker.complete());  // the old epoch's FINISHED does not finish the new one
  EXPECT_TRUE(tracker.accept("s", kEpoch + 1, 0));
  EXPECT_EQ(tracker.missed(), 0u);  // seq 0 is the new stream's first, not a repeat
  // A late sample of the ended epoch is not fed to the new stream's filters.
  EXPECT_FALSE(tracker.starts_new_epoch("s", kEpoch));
  EXPECT_FALSE(tracker.accept("s", kEpoch, 3));
  EXPECT_EQ(tracker.ignored(), 1u);
  EXPECT_TRUE(tracker.accept("s", kEpoch + 1, 1));
  tracker.on_finished("s", kEpoch + 1, 2);
  EXPECT_TRUE(tracker.complete());
  EXPECT_EQ(tracker.position().epoch, kEpoch + 1);
}

TEST(ResumeDecision, StartsFreshOnAnotherEpochOfTheSameSource) {
  // Same source, a seq just after the checkpoint: without the epoch this would resume.
  EXPECT_TRUE(decide_resume(checkpointed(99), "s", kEpoch, 100, 1001.0).resume);
  const auto restarted = decide_resume(checkpointed(99), "s", kEpoch + 1, 100, 1001.0);
  EXPECT_FALSE(restarted.resume);
  EXPECT_NE(restarted.reason.find("epoch"), std::string::npos) << restarted.reason;
  EXPECT_NE(restarted.reason.find("restarted"), std::string::npos) << restarted.reason;
}

TEST(StreamTracker, AResumeContinuesTheCheckpointedEpoch) {
  StreamTracker tracker("");
  tracker.resume(checkpointed(99));
  EXPECT_EQ(tracker.epoch(), kEpoch);
  EXPECT_FALSE(tracker.starts_new_epoch("s", kEpoch));
  EXPECT_TRUE(tracker.starts_new_epoch("s", kEpoch + 7));
}

}  // namespace
}  // namespace grindid::estimator
