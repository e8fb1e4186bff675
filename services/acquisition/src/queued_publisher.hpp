// The writer thread between the sensor loop and the DDS writer: the loop hands each sample to
// a bounded queue and goes back to its source; the thread publishes from the queue, everything
// queued at once (up to max_batch samples) as one batch. It never waits for a batch to fill: when
// the DDS writer keeps up (real time) each batch is the one sample that came, with no added
// latency; when it falls behind, the batches grow with the backlog. A DDS stall
// (a restarted reader being sent the history, a reader that does not acknowledge) then holds up
// only this thread: real-time sources drop and count what does not fit in the queue instead of
// falling behind the sensor; --speed 0 replay waits for room (nothing is lost).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "grindid/app/bounded_queue.hpp"
#include "grindid/app/rate_limited_log.hpp"
#include "grindid/dds/ack_deadline.hpp"
#include "grindid/dds/matching.hpp"
#include "sample_source.hpp"

namespace grindid::acquisition {

enum class WhenQueueFull {
  kDrop,  // live and real-time paced sources: the loop never waits
  kWait,  // --speed 0: the loop waits for room (back-pressure, nothing lost)
};

class QueuedPublisher {
 public:
  // Publishes consecutive samples as one batch on the writer thread (StreamPublisher::publish);
  // false when keep_waiting said stop before they were published.
  using PublishFn = std::function<bool(const std::vector<SourceSample>&, const dds::KeepWaiting&)>;

  // Starts the writer thread.
  QueuedPublisher(PublishFn publish, std::size_t capacity, WhenQueueFull when_full,
                  std::size_t max_batch = 1);
  // Abandons what is still queued and joins the thread (drain() is the orderly end).
  ~QueuedPublisher();
  QueuedPublisher(const QueuedPublisher&) = delete;
  QueuedPublisher& operator=(const QueuedPublisher&) = delete;

  // Hands one sample to the writer thread. kDrop: returns at once, a full queue drops it (counted
  // in overflows()). kWait: waits for room while keep_waiting says so; false when it said stop.
  // Rethrows a DdsError the writer thread hit.
  bool offer(SourceSample sample, const dds::KeepWaiting& keep_waiting);

  // Ends the stream: the thread publishes what is queued until deadline passes, then gives up
  // on the rest (counted in unpublished()). Returns once the thread ended; rethrows its error.
  // while_waiting (when set) is called every few ms meanwhile (the status cadence goes on).
  void drain(dds::AckDeadline& deadline, const std::function<void()>& while_waiting = {});

  std::uint64_t overflows() const { return overflows_; }
  // Samples queued but never published (left when the drain's deadline passed).
  std::uint64_t unpublished() const { return unpublished_; }
  std::size_t capacity() const { return queue_.capacity(); }
  // The longest single publish (of one batch) so far: how long a DDS stall held the writer thread
  // up (at
  // --speed 0 it includes the acknowledgement-window waits).
  std::chrono::milliseconds longest_publish() const {
    return std::chrono::milliseconds(longest_publish_ms_.load());
  }

 private:
  void run();
  void rethrow_writer_error();

  PublishFn publish_;
  const WhenQueueFull when_full_;
  const std::size_t max_batch_;
  app::BoundedQueue<SourceSample> queue_;
  std::atomic<bool> abandon_{false};
  std::atomic<bool> writer_ended_{false};
  std::atomic<std::uint64_t> overflows_{0};
  std::atomic<std::int64_t> longest_publish_ms_{0};
  std::uint64_t unpublished_ = 0;
  app::RateLimitedLog overflow_log_;  // the sensor loop's only
  std::mutex error_mutex_;
  std::exception_ptr writer_error_;
  std::thread writer_;  // last: started once everything above exists
};

}  // namespace grindid::acquisition
