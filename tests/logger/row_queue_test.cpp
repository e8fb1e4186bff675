#include "row_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <variant>

namespace grindid::logger {
namespace {

using namespace std::chrono_literals;

RowQueue::Rows samples(std::uint64_t first, std::uint64_t count) {
  RowQueue::Rows rows;
  for (std::uint64_t seq = first; seq < first + count; ++seq) {
    store::SampleRow row;
    row.source_id = "sim-1";
    row.seq = seq;
    rows.emplace_back(row);
  }
  return rows;
}

std::uint64_t seq_of(const store::StoredRow& row) {
  return std::get<store::SampleRow>(row).seq;
}

// The seqs of a pop's chunks, in the order handed out.
std::vector<std::uint64_t> seqs_of(const RowQueue::Chunks& chunks) {
  std::vector<std::uint64_t> seqs;
  for (const auto& rows : chunks) {
    for (const auto& row : rows) seqs.push_back(seq_of(row));
  }
  return seqs;
}

TEST(RowQueue, HandsOutWhatWasPushedInOrderAndEndsOnlyWhenClosedAndEmpty) {
  RowQueue queue(100);
  auto first = samples(0, 3);
  auto second = samples(3, 2);
  queue.push(first);
  queue.push(second);
  EXPECT_TRUE(first.empty());
  EXPECT_EQ(queue.size(), 5u);
  queue.close();
  RowQueue::Chunks out;
  ASSERT_TRUE(queue.pop(out, 0ms));  // closed, but rows are left: they are handed out first
  EXPECT_EQ(seqs_of(out), (std::vector<std::uint64_t>{0, 1, 2, 3, 4}));
  EXPECT_FALSE(queue.pop(out, 0ms));
  EXPECT_TRUE(out.empty());
}

TEST(RowQueue, AFullQueueHasNoRoomUntilTheStoreSidePops) {
  RowQueue queue(4);
  EXPECT_TRUE(queue.wait_for_room(0ms));
  auto rows = samples(0, 4);
  queue.push(rows);
  EXPECT_FALSE(queue.wait_for_room(10ms));
  RowQueue::Chunks out;
  ASSERT_TRUE(queue.pop(out, 0ms));
  EXPECT_TRUE(queue.wait_for_room(0ms));
  // An open, empty queue waits and then says there may be more.
  EXPECT_TRUE(queue.pop(out, 1ms));
  EXPECT_TRUE(out.empty());
}

// The DDS side takes only while there is room, against a slow store side: every row arrives,
// in order, and the queue never grows past its bound plus one push.
TEST(RowQueue, BackPressureLosesNothingAndBoundsTheQueue) {
  constexpr std::uint64_t kRows = 20000;
  constexpr std::uint64_t kPerPush = 50;
  RowQueue queue(500);
  std::atomic<std::size_t> largest{0};
  std::thread producer([&] {
    for (std::uint64_t seq = 0; seq < kRows;) {
      if (!queue.wait_for_room(100ms)) continue;  // full: take nothing now
      auto rows = samples(seq, kPerPush);
      queue.push(rows);
      seq += kPerPush;
      const auto size = queue.size();
      if (size > largest.load()) largest.store(size);
    }
    queue.close();
  });
  std::uint64_t expected = 0;
  bool in_order = true;
  RowQueue::Chunks out;
  while (queue.pop(out, 100ms)) {
    for (const auto seq : seqs_of(out)) in_order = in_order && seq == expected++;
    std::this_thread::sleep_for(100us);  // a store slower than the producer
  }
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(expected, kRows);
  EXPECT_LE(largest.load(), 500 + kPerPush);
}

// The store side's written chunks come back to the DDS side with their storage: in the steady
// state no round of rows allocates.
TEST(RowQueue, WrittenChunksComeBackToTheDdsSideWithTheirStorage) {
  RowQueue queue(1000);
  auto rows = samples(0, 100);
  const auto* storage = rows.data();
  queue.push(rows);
  EXPECT_TRUE(rows.empty());
  RowQueue::Chunks out;
  ASSERT_TRUE(queue.pop(out, 0ms));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].data(), storage);  // moved, not copied
  rows = samples(100, 1);
  queue.push(rows);
  ASSERT_TRUE(queue.pop(out, 0ms));  // hands the first chunk back
  EXPECT_EQ(seqs_of(out), std::vector<std::uint64_t>{100});
  rows = samples(101, 1);
  queue.push(rows);
  EXPECT_TRUE(rows.empty());
  EXPECT_EQ(rows.data(), storage);
  EXPECT_GE(rows.capacity(), 100u);
}

// A store thread that died must not leave the DDS side waiting for room for ever.
TEST(RowQueue, AnAbandonedQueueAlwaysHasRoomAndKeepsNothing) {
  RowQueue queue(2);
  auto rows = samples(0, 2);
  queue.push(rows);
  std::thread waiter([&] { EXPECT_TRUE(queue.wait_for_room(10s)); });
  std::this_thread::sleep_for(10ms);
  queue.abandon();
  waiter.join();
  rows = samples(2, 3);
  queue.push(rows);
  EXPECT_EQ(queue.size(), 0u);
}

}  // namespace
}  // namespace grindid::logger
