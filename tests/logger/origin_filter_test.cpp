#include "origin_filter.hpp"

#include <gtest/gtest.h>

namespace grindid::logger {
namespace {

dds::WriterId writer(std::uint8_t participant, std::uint8_t entity = 1) {
  dds::WriterId id{};
  id.fill(participant);
  id[15] = entity;
  return id;
}

const dds::StreamOrigins::StillMatched kAlive = [](const dds::WriterId&) { return true; };
const dds::StreamOrigins::StillMatched kGone = [](const dds::WriterId&) { return false; };

TEST(OriginFilter, RowsOfAStreamComeOnlyFromItsOwnerWhileItLives) {
  OriginFilter filter;
  EXPECT_EQ(filter.admit("sample", "source a", "a", 0, writer(1), kAlive), Refusal::kNone);
  EXPECT_EQ(filter.admit("sample", "source a", "a", 1, writer(2), kAlive), Refusal::kForeign);
  EXPECT_EQ(filter.admit("sample", "source a", "a", 1, writer(1), kAlive), Refusal::kNone);
  EXPECT_EQ(filter.foreign(), 1u);
  // The owner died: a restarted source takes the stream over.
  EXPECT_EQ(filter.admit("sample", "source a", "a", 2, writer(3), kGone), Refusal::kNone);
  EXPECT_EQ(filter.admit("sample", "source a", "a", 3, writer(1), kAlive), Refusal::kForeign);
}

TEST(OriginFilter, StatusAndTruthMaySpeakOnlyForTheirOwnStreamAndNeverBindIt) {
  OriginFilter filter;
  // Before any sample, a status is heard from anyone, and binds nothing.
  EXPECT_TRUE(filter.speaks_for("source status", "source a", writer(2)));
  EXPECT_EQ(filter.admit("sample", "source a", "a", 0, writer(1, 4), kAlive), Refusal::kNone);
  EXPECT_TRUE(filter.speaks_for("source status", "source a", writer(1, 9)));  // same participant
  EXPECT_FALSE(filter.speaks_for("source status", "source a", writer(2)));
  EXPECT_EQ(filter.foreign(), 1u);
}

TEST(OriginFilter, SeqsThatNoStreamCanHaveAreRefused) {
  OriginFilter filter;
  EXPECT_EQ(filter.admit("sample", "source a", "a", UINT64_MAX, writer(1), kAlive),
            Refusal::kImplausibleSeq);
  EXPECT_EQ(filter.admit("sample", "source a", "a", dds::kMaxSeq + 1, writer(1), kAlive),
            Refusal::kImplausibleSeq);
  EXPECT_EQ(filter.admit("sample", "source a", "a", 10, writer(1), kAlive), Refusal::kNone);
  EXPECT_EQ(filter.admit("sample", "source a", "a", 10 + dds::kMaxSeqJump + 1, writer(1), kAlive),
            Refusal::kImplausibleSeq);
  // A real gap and a repeat are the store's business (counted as missing / duplicate there).
  EXPECT_EQ(filter.admit("sample", "source a", "a", 5000, writer(1), kAlive), Refusal::kNone);
  EXPECT_EQ(filter.admit("sample", "source a", "a", 10, writer(1), kAlive), Refusal::kNone);
  EXPECT_EQ(filter.implausible(), 3u);
  // The refused seqs did not move the stream: its last seq is still 5000.
  EXPECT_EQ(filter.admit("sample", "source a", "a", 5000 + dds::kMaxSeqJump, writer(1), kAlive),
            Refusal::kNone);
}

TEST(OriginFilter, AnImplausibleSeqDoesNotBindTheStream) {
  OriginFilter filter;
  EXPECT_EQ(filter.admit("sample", "source a", "a", UINT64_MAX, writer(2), kAlive),
            Refusal::kImplausibleSeq);
  EXPECT_EQ(filter.admit("sample", "source a", "a", 0, writer(1), kAlive), Refusal::kNone);
}

}  // namespace
}  // namespace grindid::logger
