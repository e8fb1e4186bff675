// The writer thread and its queue without DDS: a publish function that the test holds up stands
// in for a stalled DataWriter.
#include "queued_publisher.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace grindid::acquisition {
namespace {

using namespace std::chrono_literals;

SourceSample sample_at(double time_s) {
  SourceSample s;
  s.time_s = time_s;
  return s;
}

// Publishes into a list; while held, the first publish waits (as a stalled writer does) until
// released or told to stop.
class HeldWriter {
 public:
  QueuedPublisher::PublishFn publish_fn() {
    return [this](const std::vector<SourceSample>& batch, const dds::KeepWaiting& keep_waiting) {
      entered_ = true;
      while (held_) {
        if (keep_waiting && !keep_waiting()) return false;
        std::this_thread::sleep_for(1ms);
      }
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& s : batch) published_.push_back(s.time_s);
      batch_sizes_.push_back(batch.size());
      return true;
    };
  }
  void release() { held_ = false; }
  // Until the writer thread is inside publish (holding one sample).
  void wait_until_entered() {
    while (!entered_) std::this_thread::sleep_for(1ms);
  }
  std::vector<double> published() {
    std::lock_guard<std::mutex> lock(mutex_);
    return published_;
  }
  std::vector<std::size_t> batch_sizes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return batch_sizes_;
  }

 private:
  std::atomic<bool> held_{true};
  std::atomic<bool> entered_{false};
  std::mutex mutex_;
  std::vector<double> published_;
  std::vector<std::size_t> batch_sizes_;
};

dds::AckDeadline deadline_in(std::chrono::milliseconds time) {
  return dds::AckDeadline(time, time, [] { return false; });
}

TEST(QueuedPublisher, DropModeCountsExactlyWhatDidNotFit) {
  HeldWriter writer;
  QueuedPublisher queued(writer.publish_fn(), 4, WhenQueueFull::kDrop);
  ASSERT_TRUE(queued.offer(sample_at(0), {}));
  writer.wait_until_entered();  // sample 0 is in the stalled write, the queue is empty
  for (int i = 1; i <= 10; ++i) EXPECT_TRUE(queued.offer(sample_at(i), {}));  // never waits
  EXPECT_EQ(queued.overflows(), 6u);  // 1-4 fit, 5-10 dropped
  writer.release();
  auto deadline = deadline_in(10s);
  queued.drain(deadline);
  EXPECT_EQ(writer.published(), (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(queued.unpublished(), 0u);
}

TEST(QueuedPublisher, WaitModeLosesNothing) {
  HeldWriter writer;
  writer.release();
  QueuedPublisher queued(writer.publish_fn(), 2, WhenQueueFull::kWait);
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(queued.offer(sample_at(i), [] { return true; }));
  auto deadline = deadline_in(10s);
  queued.drain(deadline);
  const auto published = writer.published();
  ASSERT_EQ(published.size(), 200u);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(published[i], i);
  EXPECT_EQ(queued.overflows(), 0u);
}

TEST(QueuedPublisher, ABacklogGoesOutInBatchesAndAnIdleWriterSendsEachSampleAtOnce) {
  HeldWriter writer;
  QueuedPublisher queued(writer.publish_fn(), 16, WhenQueueFull::kDrop, 4);
  ASSERT_TRUE(queued.offer(sample_at(0), {}));
  writer.wait_until_entered();  // sample 0 alone in the stalled write
  for (int i = 1; i <= 10; ++i) ASSERT_TRUE(queued.offer(sample_at(i), {}));
  writer.release();
  while (writer.published().size() < 11) std::this_thread::sleep_for(1ms);
  // The writer now keeps up: one sample, one batch, without waiting for more.
  for (int i = 11; i <= 13; ++i) {
    ASSERT_TRUE(queued.offer(sample_at(i), {}));
    while (writer.published().size() < static_cast<std::size_t>(i + 1)) {
      std::this_thread::sleep_for(1ms);
    }
  }
  auto deadline = deadline_in(10s);
  queued.drain(deadline);
  std::vector<double> expected;
  for (int i = 0; i <= 13; ++i) expected.push_back(i);
  EXPECT_EQ(writer.published(), expected);
  EXPECT_EQ(writer.batch_sizes(), (std::vector<std::size_t>{1, 4, 4, 2, 1, 1, 1}));
}

TEST(QueuedPublisher, WaitModeGivesUpWhenToldToStop) {
  HeldWriter writer;
  QueuedPublisher queued(writer.publish_fn(), 1, WhenQueueFull::kWait);
  ASSERT_TRUE(queued.offer(sample_at(0), {}));
  writer.wait_until_entered();
  ASSERT_TRUE(queued.offer(sample_at(1), {}));  // fills the queue
  int polls = 0;
  EXPECT_FALSE(queued.offer(sample_at(2), [&] { return ++polls < 3; }));
  EXPECT_EQ(queued.overflows(), 0u);  // refused, not dropped: the caller knows
}

TEST(QueuedPublisher, DrainStopsAtTheDeadlineAndCountsWhatWasLeft) {
  HeldWriter writer;  // never released: the writer stays stalled
  QueuedPublisher queued(writer.publish_fn(), 8, WhenQueueFull::kDrop);
  ASSERT_TRUE(queued.offer(sample_at(0), {}));
  writer.wait_until_entered();
  for (int i = 1; i <= 3; ++i) queued.offer(sample_at(i), {});
  const auto started = std::chrono::steady_clock::now();
  auto deadline = deadline_in(100ms);
  queued.drain(deadline);
  EXPECT_LT(std::chrono::steady_clock::now() - started, 5s);
  EXPECT_TRUE(writer.published().empty());
  EXPECT_EQ(queued.unpublished(), 4u);  // the one in the stalled write and the three queued
}

TEST(QueuedPublisher, RecordsTheLongestHoldUpOfTheWriter) {
  HeldWriter writer;
  QueuedPublisher queued(writer.publish_fn(), 4, WhenQueueFull::kDrop);
  EXPECT_EQ(queued.longest_publish().count(), 0);
  ASSERT_TRUE(queued.offer(sample_at(0), {}));
  writer.wait_until_entered();
  std::this_thread::sleep_for(60ms);  // the first write stays held at least this long
  writer.release();
  ASSERT_TRUE(queued.offer(sample_at(1), {}));
  auto deadline = deadline_in(10s);
  queued.drain(deadline);
  ASSERT_EQ(writer.published().size(), 2u);
  EXPECT_GE(queued.longest_publish().count(), 60);
}

TEST(QueuedPublisher, AWriterErrorReachesTheSensorLoop) {
  QueuedPublisher queued(
      [](const std::vector<SourceSample>&, const dds::KeepWaiting&) -> bool {
        throw std::runtime_error("write failed");
      },
      4, WhenQueueFull::kDrop);
  queued.offer(sample_at(0), {});
  auto deadline = deadline_in(10s);
  EXPECT_THROW(queued.drain(deadline), std::runtime_error);
}

}  // namespace
}  // namespace grindid::acquisition
