#include "stream_publisher.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

#include "grindid/dds/batches.hpp"
#include "grindid/dds/writer_history.hpp"

namespace grindid::acquisition {

namespace msg = dds::msg;
using dds::ContactBatchMsg;
using dds::SimTruthMsg;
using dds::SourceStatusMsg;

namespace {

// The FINISHED status is small and reaches a live reader within milliseconds; this is how long
// it is waited for when the samples used up the deadline.
constexpr std::chrono::milliseconds kFinishedStatusWait{250};

// Slices of the window wait, so a stop is seen promptly.
constexpr std::chrono::milliseconds kWindowWaitSlice{50};

// Slices of the final wait for the samples' acknowledgements, between which the status cadence
// goes on: well below the 1 s status period, so a status is at most this late.
constexpr std::chrono::milliseconds kFinishWaitSlice{250};

}  // namespace

StreamPublisher::StreamPublisher(int domain_id, const std::string& participant_profile,
                                 StreamIdentity identity, bool with_truth,
                                 std::size_t history_batches, AckWindow ack_window)
    : identity_(std::move(identity)),
      participant_(dds::ParticipantOptions{domain_id, participant_profile,
                                           "grindid-acquisition/" + identity_.source_id}),
      samples_(participant_, dds::kSamplesWriterProfile, dds::MessageTraits<ContactBatchMsg>::topic,
               dds::whole_history(history_batches)),
      status_(participant_, dds::kSourceStatusWriterProfile),
      ack_window_(ack_window) {
  batch_.source_id(identity_.source_id);
  batch_.epoch(identity_.epoch);
  batch_.points().reserve(dds::kMaxBatchPoints);
  if (with_truth) {
    truth_ =
        std::make_unique<dds::TypedWriter<SimTruthMsg>>(participant_, dds::kSimTruthWriterProfile);
  }
}

bool StreamPublisher::wait_for_readers(int count, std::chrono::milliseconds timeout,
                                       const dds::KeepWaiting& keep_waiting) {
  return samples_.wait_for_readers(static_cast<std::size_t>(count), timeout, keep_waiting);
}

bool StreamPublisher::publish_truth_if_new_segment(const SourceSample& sample, std::uint64_t seq,
                                                   const dds::KeepWaiting& keep_waiting) {
  const bool begins = truth_ && sample.segment >= 0 && sample.segment != current_segment_;
  if (!begins) {
    current_segment_ = sample.segment;
    return true;
  }
  SimTruthMsg truth;
  truth.source_id(identity_.source_id);
  truth.epoch(identity_.epoch);
  truth.seq_begin(seq);
  truth.stamp_s(sample.time_s);
  truth.power_setpoint_w(sample.power_w);
  truth.stiffness(sample.true_stiffness);
  truth.damping(sample.true_damping);
  truth.exponent(sample.true_exponent);
  if (!truth_->write(truth, keep_waiting)) return false;
  current_segment_ = sample.segment;
  spdlog::info("segment {} begins at seq {}: {} W, true h {:.4g}, b {:.4g}, n {:.3g}",
               sample.segment, seq, sample.power_w, sample.true_stiffness, sample.true_damping,
               sample.true_exponent);
  return true;
}

bool StreamPublisher::publish(const std::vector<SourceSample>& samples,
                              const dds::KeepWaiting& keep_waiting) {
  if (samples.empty()) return true;
  if (samples.size() > dds::kMaxBatchPoints) {
    throw std::invalid_argument("a batch of " + std::to_string(samples.size()) +
                                " samples (at most " + std::to_string(dds::kMaxBatchPoints) + ")");
  }
  const std::uint64_t first_seq = published_;
  auto& points = batch_.points();
  points.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& sample = samples[i];
    if (!publish_truth_if_new_segment(sample, first_seq + i, keep_waiting)) return false;
    auto& point = points[i];
    point.stamp_s(sample.time_s);
    point.penetration_m(sample.penetration_m);
    point.velocity_mps(sample.velocity_mps);
    point.force_n(sample.force_n);
    point.power_setpoint_w(sample.power_w);
    point.in_contact(sample.in_contact);
    point.utc_s(sample.utc_s);
  }
  batch_.first_seq(first_seq);
  if (!samples_.write(batch_, keep_waiting)) return false;
  published_ += samples.size();
  ++batches_;
  if (ack_window_.window > 0 && batches_ - window_start_ >= ack_window_.window) {
    wait_for_window(keep_waiting);
  }
  return true;
}

void StreamPublisher::wait_for_window(const dds::KeepWaiting& keep_waiting) {
  const auto started = std::chrono::steady_clock::now();
  const auto give_up_at = started + ack_window_.stall_timeout;
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    const auto slice =
        std::min<std::chrono::steady_clock::duration>(kWindowWaitSlice, give_up_at - now);
    if (slice.count() > 0 && samples_.wait_for_acknowledgments(
                                 std::chrono::duration_cast<std::chrono::milliseconds>(slice))) {
      break;
    }
    if (keep_waiting && !keep_waiting()) return;
    if (std::chrono::steady_clock::now() >= give_up_at) {
      stall_log_.warn("ack stall",
                      fmt::format("a sample reader did not acknowledge samples {}-{} within {} ms "
                                  "({} reader(s) matched): going on without it (it misses the "
                                  "samples overwritten before it acknowledges)",
                                  window_start_seq_, published_ - 1,
                                  ack_window_.stall_timeout.count(), samples_.matched_readers()));
      break;
    }
  }
  window_start_ = batches_;
  window_start_seq_ = published_;
}

void StreamPublisher::publish_status(bool finished, double rate_hz, const SourceSample& last,
                                     const dds::SourceCounters& counters) {
  SourceStatusMsg status;
  status.source_id(identity_.source_id);
  status.source_kind(identity_.source_kind);
  status.epoch(identity_.epoch);
  status.state(finished ? msg::SOURCE_FINISHED : msg::SOURCE_RUNNING);
  status.samples_published(published_);
  status.rate_hz(rate_hz);
  status.in_contact(last.in_contact);
  status.power_setpoint_w(last.power_w);
  dds::set_counters(status, counters);
  // KEEP_LAST 1 never blocks, so a plain write is enough.
  status_.write(status);
}

bool StreamPublisher::wait_for_samples_acknowledged(dds::AckDeadline& deadline,
                                                    const std::function<void()>& while_waiting) {
  for (;;) {
    const auto left = deadline.remaining();
    if (samples_.wait_for_acknowledgments(std::min(left, kFinishWaitSlice))) return true;
    if (left <= kFinishWaitSlice) return false;
    if (while_waiting) while_waiting();
  }
}

bool StreamPublisher::finish(double rate_hz, const SourceSample& last, dds::AckDeadline& deadline,
                             const dds::SourceCounters& counters,
                             const std::function<void()>& while_waiting) {
  const auto started = std::chrono::steady_clock::now();
  const auto waited_ms = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                                 started)
        .count();
  };
  // FINISHED only once the samples are acknowledged: a reader that got FINISHED before the last
  // samples (another topic, no order between them) would take those for a source running again.
  bool acknowledged = wait_for_samples_acknowledged(deadline, while_waiting);
  if (!acknowledged) {
    spdlog::warn("not every sample was acknowledged after {} ms ({} reader(s) matched)",
                 waited_ms(), samples_.matched_readers());
  }
  if (truth_ && !truth_->wait_for_acknowledgments(deadline)) acknowledged = false;
  publish_status(true, rate_hz, last, counters);
  if (!status_.wait_for_acknowledgments(std::max(deadline.remaining(), kFinishedStatusWait))) {
    spdlog::warn("the FINISHED status was not acknowledged after {} ms", waited_ms());
    acknowledged = false;
  }
  return acknowledged;
}

}  // namespace grindid::acquisition
