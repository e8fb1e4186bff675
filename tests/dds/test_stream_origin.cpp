#include <gtest/gtest.h>

#include "grindid/dds/stream_origin.hpp"

namespace grindid::dds {
namespace {

WriterId writer(std::uint8_t participant, std::uint8_t entity) {
  WriterId id{};
  id.fill(participant);
  id[15] = entity;
  return id;
}

const StreamOrigins::StillMatched kAlive = [](const WriterId&) { return true; };
const StreamOrigins::StillMatched kGone = [](const WriterId&) { return false; };

TEST(StreamOrigins, TheFirstWriterOwnsTheStreamAndOthersAreForeignWhileItLives) {
  StreamOrigins origins;
  EXPECT_EQ(origins.on_sample("cell-1", writer(1, 3), kAlive), Origin::kOwner);
  EXPECT_EQ(origins.on_sample("cell-1", writer(1, 3), kAlive), Origin::kOwner);
  EXPECT_EQ(origins.on_sample("cell-1", writer(2, 3), kAlive), Origin::kForeign);
  EXPECT_EQ(origins.on_sample("cell-1", writer(2, 3), kAlive), Origin::kForeign);
  EXPECT_EQ(origins.foreign(), 2u);
  // Another stream is another owner.
  EXPECT_EQ(origins.on_sample("cell-2", writer(2, 3), kAlive), Origin::kOwner);
  EXPECT_EQ(origins.owner("cell-1"), participant_of(writer(1, 3)));
  EXPECT_EQ(origins.owner("cell-2"), participant_of(writer(2, 3)));
  EXPECT_FALSE(origins.owner("cell-3").has_value());
}

TEST(StreamOrigins, AWriterOfTheOwnersParticipantIsTheOwner) {
  StreamOrigins origins;
  origins.on_sample("cell-1", writer(1, 3), kAlive);
  EXPECT_EQ(origins.on_sample("cell-1", writer(1, 7), kAlive), Origin::kOwner);
  EXPECT_EQ(origins.foreign(), 0u);
}

TEST(StreamOrigins, ANewWriterTakesOverOnlyOnceTheOwnerIsUnmatched) {
  StreamOrigins origins;
  origins.on_sample("cell-1", writer(1, 3), kAlive);
  const WriterId owner = writer(1, 3);
  bool owner_alive = true;
  const StreamOrigins::StillMatched matched = [&](const WriterId& w) {
    return w == owner && owner_alive;
  };
  EXPECT_EQ(origins.on_sample("cell-1", writer(4, 3), matched), Origin::kForeign);
  owner_alive = false;
  EXPECT_EQ(origins.on_sample("cell-1", writer(4, 3), matched), Origin::kTakeover);
  EXPECT_EQ(origins.owner("cell-1"), participant_of(writer(4, 3)));
  // The old owner, should it come back, is now the foreign one while the new owner lives.
  EXPECT_EQ(origins.on_sample("cell-1", writer(1, 3), kAlive), Origin::kForeign);
  EXPECT_EQ(origins.on_sample("cell-1", writer(1, 3), kGone), Origin::kTakeover);
}

TEST(StreamOrigins, OnlyTheOwnerMaySpeakForAStreamOnceItHasOne) {
  StreamOrigins origins;
  const ParticipantId first = participant_of(writer(1, 3));
  const ParticipantId other = participant_of(writer(2, 3));
  EXPECT_TRUE(origins.may_speak_for("cell-1", other));  // no owner yet
  origins.on_sample("cell-1", writer(1, 3), kAlive);
  EXPECT_TRUE(origins.may_speak_for("cell-1", first));
  EXPECT_FALSE(origins.may_speak_for("cell-1", other));
}

TEST(PlausibleSeq, RefusesSeqsBeyondTheStoreAndJumpsNoOutageExplains) {
  EXPECT_TRUE(plausible_seq(std::nullopt, 0));
  EXPECT_TRUE(plausible_seq(std::nullopt, kMaxSeq));
  EXPECT_FALSE(plausible_seq(std::nullopt, kMaxSeq + 1));
  EXPECT_FALSE(plausible_seq(std::nullopt, UINT64_MAX));
  EXPECT_TRUE(plausible_seq(100, 101));
  EXPECT_TRUE(plausible_seq(100, 100 + kMaxSeqJump));
  EXPECT_FALSE(plausible_seq(100, 101 + kMaxSeqJump));
  EXPECT_TRUE(plausible_seq(100, 3));  // resent history
}

TEST(StreamOrigins, ParticipantsPrintAsShortHex) {
  ParticipantId id{};
  id[0] = 0x0f;
  id[11] = 0xa3;
  EXPECT_EQ(to_string(id), "0f.00.00.00.00.00.00.00.00.00.00.a3");
}

}  // namespace
}  // namespace grindid::dds
