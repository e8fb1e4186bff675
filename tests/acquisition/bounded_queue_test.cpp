#include "grindid/app/bounded_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace grindid::app {
namespace {

using namespace std::chrono_literals;

TEST(BoundedQueue, RefusesAZeroCapacity) {
  EXPECT_THROW(BoundedQueue<int>(0), std::invalid_argument);
}

TEST(BoundedQueue, TryPushRefusesWhenFullAndKeepsOrder) {
  BoundedQueue<int> queue(2);
  EXPECT_TRUE(queue.try_push(1));
  EXPECT_TRUE(queue.try_push(2));
  EXPECT_FALSE(queue.try_push(3));  // full: refused at once, nothing replaced
  EXPECT_EQ(queue.size(), 2u);
  EXPECT_EQ(queue.pop(0ms), 1);
  EXPECT_TRUE(queue.try_push(4));
  EXPECT_EQ(queue.pop(0ms), 2);
  EXPECT_EQ(queue.pop(0ms), 4);
  EXPECT_EQ(queue.pop(0ms), std::nullopt);
}

TEST(BoundedQueue, PushWaitsForRoomUntilTheConsumerTakes) {
  BoundedQueue<int> queue(1);
  ASSERT_TRUE(queue.try_push(1));
  std::atomic<bool> pushed{false};
  std::thread producer([&] {
    pushed = queue.push(
        2, [] { return true; }, 1ms);
  });
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(pushed) << "push did not wait for room";
  EXPECT_EQ(queue.pop(1s), 1);
  producer.join();
  EXPECT_TRUE(pushed);
  EXPECT_EQ(queue.pop(1s), 2);
}

TEST(BoundedQueue, PushGivesUpWhenToldToStop) {
  BoundedQueue<int> queue(1);
  ASSERT_TRUE(queue.try_push(1));
  int polls = 0;
  EXPECT_FALSE(queue.push(
      2, [&] { return ++polls < 3; }, 1ms));
  EXPECT_EQ(polls, 3);
  EXPECT_EQ(queue.size(), 1u);
}

TEST(BoundedQueue, CloseWakesAWaitingProducerAndRefusesMore) {
  BoundedQueue<int> queue(1);
  ASSERT_TRUE(queue.try_push(1));
  std::atomic<int> result{-1};
  std::thread producer([&] { result = queue.push(2, {}, 1s) ? 1 : 0; });
  std::this_thread::sleep_for(20ms);
  queue.close();
  producer.join();
  EXPECT_EQ(result, 0);
  EXPECT_FALSE(queue.try_push(3));
}

TEST(BoundedQueue, ClosedQueueDrainsThenIsDone) {
  BoundedQueue<int> queue(4);
  queue.try_push(1);
  queue.try_push(2);
  queue.close();
  EXPECT_FALSE(queue.done());
  EXPECT_EQ(queue.pop(0ms), 1);
  EXPECT_EQ(queue.pop(0ms), 2);
  EXPECT_TRUE(queue.done());
  // A closed, empty queue answers at once instead of waiting out the timeout.
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(queue.pop(10s), std::nullopt);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
}

TEST(BoundedQueue, ClearCountsWhatWasLeft) {
  BoundedQueue<int> queue(8);
  for (int i = 0; i < 5; ++i) queue.try_push(i);
  EXPECT_EQ(queue.clear(), 5u);
  EXPECT_EQ(queue.size(), 0u);
  EXPECT_EQ(queue.clear(), 0u);
}

// One producer that drops on a full queue, one slow consumer: every item is either taken, in
// order, or refused; none is lost silently or duplicated.
TEST(BoundedQueue, EveryItemIsTakenOrRefusedUnderContention) {
  constexpr int kItems = 20000;
  BoundedQueue<int> queue(64);
  std::vector<int> taken;
  std::thread consumer([&] {
    while (!queue.done()) {
      if (auto item = queue.pop(5ms)) taken.push_back(*item);
    }
  });
  int refused = 0;
  for (int i = 0; i < kItems; ++i) {
    if (!queue.try_push(i)) ++refused;
  }
  queue.close();
  consumer.join();
  EXPECT_EQ(static_cast<int>(taken.size()) + refused, kItems);
  for (std::size_t i = 1; i < taken.size(); ++i) {
    ASSERT_LT(taken[i - 1], taken[i]) << "out of order at " << i;
  }
}

}  // namespace
}  // namespace grindid::app
