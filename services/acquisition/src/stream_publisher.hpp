// The DDS side of one acquisition source: participant and the writers of samples, truth and status.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "grindid/app/rate_limited_log.hpp"
#include "grindid/dds/ack_deadline.hpp"
#include "grindid/dds/conversions.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "sample_source.hpp"

namespace grindid::acquisition {

struct StreamIdentity {
  std::string source_id;
  std::string source_kind;
  std::uint64_t epoch = 0;  // stream_epoch.hpp
};

// --speed 0 flow control: the samples writer keeps only its last history_batches (KEEP_LAST), so
// a writer faster than a reader would overwrite batches that reader has not acknowledged yet.
// Every `window` batches (half the history) it waits for every reader's acknowledgements, at most
// stall_timeout: a reader that stays silent longer no longer holds the stream back. Counted in
// batches, not samples, so however full the batches are, no unacknowledged one is overwritten.
struct AckWindow {
  std::size_t window = 0;  // 0: no waiting (real-time sources: never block the stream)
  std::chrono::milliseconds stall_timeout{10000};
};

class StreamPublisher {
 public:
  // history_batches: the samples writer keeps the last this many batches (history depth and
  // resource limits, in place of the profile's), for readers that join late or come back after
  // an outage (batch_plan.hpp sizes it). Throws DdsError naming the entity that could not be
  // created.
  StreamPublisher(int domain_id, const std::string& participant_profile, StreamIdentity identity,
                  bool with_truth, std::size_t history_batches, AckWindow ack_window = {});

  // Waits until count sample readers matched; false on timeout or stop.
  bool wait_for_readers(int count, std::chrono::milliseconds timeout,
                        const dds::KeepWaiting& keep_waiting);
  std::size_t matched_readers() const { return samples_.matched_readers(); }

  // Publishes the next samples (1 to dds::kMaxBatchPoints; the first one's seq = samples
  // published so far) as one batch; false when keep_waiting said stop first. Publishes a
  // segment's truth when a simulated contact segment begins. With an ack window, waits for the
  // readers at each window's end (see AckWindow). Called from one thread only (the writer
  // thread); the getters below may be called from any.
  bool publish(const std::vector<SourceSample>& samples, const dds::KeepWaiting& keep_waiting);

  void publish_status(bool finished, double rate_hz, const SourceSample& last,
                      const dds::SourceCounters& counters = {});
  // Waits for every sample to be acknowledged, then publishes FINISHED with the total and waits
  // for that to be acknowledged too, all within the deadline (FINISHED gets a short wait of its
  // own even when the deadline passed, so the live readers hear it). False when the
  // acknowledgements did not all come in time. The samples' wait goes in slices with
  // while_waiting (when set) called between them: the caller's RUNNING status cadence, so the
  // readers hear a source that is alive while a slow reader takes seconds (the advisor's
  // silence rule, SilenceRule). FINISHED itself stays after the acknowledgements.
  bool finish(double rate_hz, const SourceSample& last, dds::AckDeadline& deadline,
              const dds::SourceCounters& counters = {},
              const std::function<void()>& while_waiting = {});

  std::uint64_t published() const { return published_; }
  std::uint64_t batches_published() const { return batches_; }
  const StreamIdentity& identity() const { return identity_; }

 private:
  // At a window's end: waits for the acknowledgements (AckWindow), or until keep_waiting says
  // stop.
  void wait_for_window(const dds::KeepWaiting& keep_waiting);
  // finish()'s wait for the samples: in slices until the deadline, while_waiting between them.
  bool wait_for_samples_acknowledged(dds::AckDeadline& deadline,
                                     const std::function<void()>& while_waiting);
  // The segment's truth, when sample (seq) begins a simulated contact segment; keeps track of
  // the segment.
  bool publish_truth_if_new_segment(const SourceSample& sample, std::uint64_t seq,
                                    const dds::KeepWaiting& keep_waiting);

  StreamIdentity identity_;
  dds::Participant participant_;
  dds::TypedWriter<dds::ContactBatchMsg> samples_;
  dds::TypedWriter<dds::SourceStatusMsg> status_;
  std::unique_ptr<dds::TypedWriter<dds::SimTruthMsg>> truth_;
  AckWindow ack_window_;
  dds::ContactBatchMsg batch_;               // reused: its points keep their storage
  std::atomic<std::uint64_t> published_{0};  // samples
  std::atomic<std::uint64_t> batches_{0};
  std::uint64_t window_start_ = 0;      // batches_ when the readers last acknowledged everything
  std::uint64_t window_start_seq_ = 0;  // published_ then (for the log)
  int current_segment_ = -1;
  app::RateLimitedLog stall_log_{std::chrono::seconds(10), 1};
};

}  // namespace grindid::acquisition
