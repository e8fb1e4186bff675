#include "queued_publisher.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <utility>

namespace grindid::acquisition {
namespace {

// How long the writer thread waits for a sample before it looks at the queue's state again.
constexpr std::chrono::milliseconds kPopWait{50};
// How often drain() checks its deadline while the thread empties the queue.
constexpr std::chrono::milliseconds kDrainPoll{5};

}  // namespace

QueuedPublisher::QueuedPublisher(PublishFn publish, std::size_t capacity, WhenQueueFull when_full,
                                 std::size_t max_batch)
    : publish_(std::move(publish)),
      when_full_(when_full),
      max_batch_(std::max<std::size_t>(1, max_batch)),
      queue_(capacity),
      writer_([this] { run(); }) {}

QueuedPublisher::~QueuedPublisher() {
  abandon_ = true;
  queue_.close();
  if (writer_.joinable()) writer_.join();
}

bool QueuedPublisher::offer(SourceSample sample, const dds::KeepWaiting& keep_waiting) {
  rethrow_writer_error();
  if (when_full_ == WhenQueueFull::kWait) {
    if (queue_.push(std::move(sample), keep_waiting)) return true;
    rethrow_writer_error();  // a failed writer closes the queue
    return false;
  }
  if (!queue_.try_push(std::move(sample))) {
    const auto dropped = ++overflows_;
    overflow_log_.warn("queue overflow",
                       fmt::format("the queue to the DDS writer is full ({} samples, the writer is "
                                   "stalled): sample dropped, {} so far",
                                   queue_.capacity(), dropped));
  }
  return true;
}

void QueuedPublisher::drain(dds::AckDeadline& deadline,
                            const std::function<void()>& while_waiting) {
  queue_.close();
  while (!writer_ended_ && deadline.remaining().count() > 0) {
    std::this_thread::sleep_for(kDrainPoll);
    if (while_waiting) while_waiting();
  }
  abandon_ = true;
  if (writer_.joinable()) writer_.join();
  unpublished_ += queue_.clear();
  rethrow_writer_error();
}

void QueuedPublisher::run() {
  const auto keep_going = [this] { return !abandon_; };
  try {
    std::vector<SourceSample> batch;
    batch.reserve(max_batch_);
    while (!abandon_ && !queue_.done()) {
      batch.clear();
      if (queue_.pop_some(batch, max_batch_, kPopWait) == 0) continue;
      const auto started = std::chrono::steady_clock::now();
      // Abandoned mid-write (the drain's deadline passed): that batch was not published.
      if (!publish_(batch, keep_going)) unpublished_ += batch.size();
      const auto took = std::chrono::duration_cast<std::chrono::milliseconds>(
                            std::chrono::steady_clock::now() - started)
                            .count();
      if (took > longest_publish_ms_) longest_publish_ms_ = took;
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(error_mutex_);
    writer_error_ = std::current_exception();
    queue_.close();
  }
  writer_ended_ = true;
}

void QueuedPublisher::rethrow_writer_error() {
  std::lock_guard<std::mutex> lock(error_mutex_);
  if (writer_error_) std::rethrow_exception(std::exchange(writer_error_, nullptr));
}

}  // namespace grindid::acquisition
