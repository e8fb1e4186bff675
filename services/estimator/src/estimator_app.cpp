#include "estimator_app.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "checkpoint_keeper.hpp"
#include "grindid/config/duration.hpp"
#include "grindid/dds/ack_deadline.hpp"
#include "grindid/dds/batch_readers.hpp"
#include "grindid/dds/batches.hpp"
#include "grindid/dds/conversions.hpp"
#include "grindid/dds/data_waiter.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "grindid/dds/writer_history.hpp"
#include "held_epoch.hpp"
#include "resume_decision.hpp"
#include "sample_answerer.hpp"
#include "source_loss_watch.hpp"
#include "stream_tracker.hpp"

namespace grindid::estimator {
namespace {

namespace msg = dds::msg;
using dds::ContactSampleMsg;
using dds::EstimateBatchMsg;
using dds::EstimateMsg;
using dds::EstimatorStatusMsg;
using dds::SourceStatusMsg;
using Clock = std::chrono::steady_clock;

// Bounds what one round of the loop takes, so status and stop requests are handled even under a
// continuous stream.
constexpr std::size_t kMaxTake = 512;

// How long a batch holding only a skipped run waits for the run to grow (out of contact in real
// time: about 100 samples per record at 512 Hz instead of one). Well within the logger's commit
// interval and the advisor's silence thresholds.
constexpr std::chrono::milliseconds kSkipRunHold{200};

// An estimator runs at most this many estimates ahead of the slowest estimate reader's
// acknowledgements (128 batches of 256 at speed 0; in real time, a wait of one round trip every
// minute or so). A reader whose history is full (the logger behind its database) refuses what
// comes next without acknowledging it and the writer resends it later: without a window the
// estimator kept sending, and at speed 0 most of its CPU went into resending batches the logger
// had refused.
constexpr std::size_t kAckWindowEstimates = 32768;
// A reader that acknowledges nothing for this long (gone without unmatching yet, or stalled)
// no longer holds the estimator back; the writer's KEEP_ALL history bounds what it may miss.
constexpr std::chrono::milliseconds kAckWindowStall{5000};

}  // namespace

EstimatorApp::EstimatorApp(EstimatorOptions options, const app::StopSignal& signal)
    : options_(std::move(options)), signal_(signal) {}

int EstimatorApp::run() {
  const auto& config = options_.estimator;
  const auto fresh_answerer = [&] {
    return SampleAnswerer(estimation::make_estimator(config,
                                                     [&config](std::string_view warning) {
                                                       spdlog::warn("{}: {}", config.id, warning);
                                                     }),
                          options_.skip_no_contact);
  };
  SampleAnswerer answerer = fresh_answerer();
  StreamTracker tracker(options_.source_id);
  CheckpointKeeper keeper(options_.checkpoint_dir, config.id, options_.checkpoint_period_s);
  std::optional<checkpoint::Checkpoint> pending = keeper.load(config);
  std::string resume_note;  // appended to the status summary after a resume
  double last_utc_s = std::numeric_limits<double>::quiet_NaN();
  const auto position = [&] {
    checkpoint::StreamPosition p = tracker.position();
    p.last_utc_s = last_utc_s;
    return p;
  };
  // The first sample of the followed stream decides (resume_decision.hpp).
  const auto decide = [&](const ContactSampleMsg& sample) {
    const auto decision = decide_resume(pending->stream, sample.source_id().to_string(),
                                        sample.epoch(), sample.seq(), sample.utc_s());
    if (decision.resume) {
      answerer.resume(pending->state);
      tracker.resume(pending->stream);
      last_utc_s = pending->stream.last_utc_s;
      resume_note = "; resumed from checkpoint at seq " + std::to_string(pending->stream.last_seq);
      spdlog::info("{}: resumed from checkpoint {} at seq {}", config.id, keeper.path(),
                   pending->stream.last_seq);
    } else {
      spdlog::warn("{}: not resuming from checkpoint {}: {}; starting fresh", config.id,
                   keeper.path(), decision.reason);
    }
    pending.reset();
  };
  SourceLossWatch loss_watch(config.id,
                             config::milliseconds_from_seconds(options_.source_lost_grace_s));

  dds::load_qos_profiles(options_.qos_file);
  dds::Participant participant(dds::ParticipantOptions{
      options_.domain_id, options_.participant_profile, "grindid-estimator/" + config.id});
  // The history in batches that keep estimates_history estimates (estimator_options.hpp),
  // allocated whole as the profile's (configs/qos.xml).
  const auto history_batches = estimate_history_batches(options_);
  dds::TypedWriter<EstimateBatchMsg> estimates(participant, dds::kEstimatesWriterProfile,
                                               dds::MessageTraits<EstimateBatchMsg>::topic,
                                               dds::whole_history(history_batches));
  dds::TypedWriter<EstimatorStatusMsg> status(participant, dds::kEstimatorStatusWriterProfile);
  dds::TypedReader<SourceStatusMsg> sources(participant, dds::kSourceStatusReaderProfile);
  dds::ContactSampleReader samples(participant, dds::kSamplesReaderProfile);
  dds::DataWaiter waiter;
  waiter.watch(samples.get());
  waiter.watch(sources.get());
  spdlog::info("{}: {} on domain {}, QoS {}; estimates at most {} per batch, history {} batches",
               config.id, answerer.estimator().summary(), options_.domain_id, options_.qos_file,
               options_.estimate_batch, history_batches);

  const auto keep_waiting = [this] { return !stop_requested(); };
  if (options_.wait_readers > 0) {
    spdlog::info("{}: waiting up to {} s for {} estimate reader(s)", config.id,
                 options_.wait_timeout_s, options_.wait_readers);
    if (!estimates.wait_for_readers(static_cast<std::size_t>(options_.wait_readers),
                                    config::milliseconds_from_seconds(options_.wait_timeout_s),
                                    keep_waiting)) {
      if (stop_requested()) return 0;
      throw std::runtime_error("only " + std::to_string(estimates.matched_readers()) + " of " +
                               std::to_string(options_.wait_readers) +
                               " estimate reader(s) matched within " +
                               std::to_string(options_.wait_timeout_s) + " s");
    }
  }
  const auto publish_status = [&](bool finished) {
    dds::StreamCounts counts{tracker.source_id(), tracker.epoch(), tracker.received(),
                             tracker.missed(), answerer.skipped_outside_contact()};
    status.write(dds::to_status_message(config, answerer.estimator().counters(), counts,
                                        answerer.estimator().summary() + resume_note, finished));
  };
  const auto on_source_status = [&](const SourceStatusMsg& s, const auto& info) {
    const bool finished = s.state() == msg::SOURCE_FINISHED;
    const std::string source_id = s.source_id().to_string();
    loss_watch.on_status(source_id, finished, s.samples_published(), Clock::now());
    if (finished) {
      tracker.on_finished(source_id, s.epoch(), s.samples_published(),
                          dds::participant_of(dds::writer_of(info)));
    }
  };
  const auto sample_writer_matched = [&samples](const dds::WriterId& writer) {
    return samples.writer_matched(writer);
  };
  bool interrupted = false;
  const auto started = std::chrono::system_clock::now();
  // Published before this process started: from the writer's durable history.
  const auto from_history = [&](const auto& info) {
    const auto published = std::chrono::seconds(info.source_timestamp.seconds()) +
                           std::chrono::nanoseconds(info.source_timestamp.nanosec());
    return published < started.time_since_epoch();
  };
  // The arrival time of the batch being taken: one clock read per batch, not per sample (the
  // watchdog's thresholds are tenths of a second), as in the logger.
  Clock::time_point taken_at = Clock::now();
  // The answers go out as one batch per round of the loop (or sooner when one is full or the
  // stream changes), so a batch of samples is answered by a batch of estimates.
  // Samples skipped out of contact go as one SkippedRun_ per run, not one estimate each.
  dds::EstimateBatcher answers(options_.estimate_batch, dds::EstimateBatcher::Skips::kAsRuns);
  std::size_t unconfirmed = 0;  // estimates written since the readers last acknowledged all
  // Since when the batch has held nothing but a skipped run that the round-end flush let grow.
  std::optional<Clock::time_point> run_held_since;
  const auto flush_answers = [&] {
    run_held_since.reset();
    if (answers.empty() || interrupted) return;
    if (!estimates.write(answers.batch(), keep_waiting)) interrupted = true;
    unconfirmed += answers.batch().estimates().size() + answers.batch().skipped().size();
    answers.clear();
    if (unconfirmed >= kAckWindowEstimates && !interrupted) {
      // In slices, cut short by a stop (dds::AckDeadline).
      dds::AckDeadline window_end(kAckWindowStall, std::chrono::milliseconds(0),
                                  [this] { return stop_requested(); });
      estimates.wait_for_acknowledgments(window_end);
      unconfirmed = 0;
    }
  };
  const auto publish_answer = [&](const EstimateMsg& estimate) {
    if (answers.add(estimate)) return;
    flush_answers();
    if (!interrupted) answers.add(estimate);
  };
  // A new epoch of the followed source: its previous stream ends here (its last status says
  // whether it was complete) and the new one gets fresh filters, never the old stream's state.
  const auto end_stream_for = [&](std::uint64_t epoch) {
    spdlog::info(
        "{}: source {} started again (epoch {} after {}): ending that stream after {} "
        "samples ({}), fresh filters for the new one",
        config.id, tracker.source_id(), epoch, tracker.epoch(), tracker.received(),
        tracker.complete() ? "complete" : "incomplete");
    flush_answers();  // the old stream's answers, before its final checkpoint
    if (!interrupted) keeper.save_final(answerer.estimator(), position());
    publish_status(tracker.complete());
    tracker.start_epoch(epoch);
    answerer = fresh_answerer();
    resume_note.clear();
    last_utc_s = std::numeric_limits<double>::quiet_NaN();
  };
  HeldEpoch held;
  const auto answer_sample = [&](const ContactSampleMsg& sample, const dds::WriterId& writer,
                                 bool published_before_start) {
    const std::string source_id = sample.source_id().to_string();
    if (tracker.starts_new_epoch(source_id, sample.epoch(), writer, sample_writer_matched)) {
      end_stream_for(sample.epoch());
    } else if (tracker.awaits_start(source_id, sample.epoch())) {
      const bool first = held.empty();
      const auto dropped_before = held.dropped();
      if (held.hold(sample, writer, published_before_start)) {
        if (first) {
          spdlog::info(
              "{}: source {} epoch {} comes from a new participant while the writer of epoch "
              "{} is still matched: holding its samples until that writer is gone",
              config.id, source_id, sample.epoch(), tracker.epoch());
        }
        return;
      }
      if (dropped_before == 0 && held.dropped() == 1) {
        spdlog::warn(
            "{}: the hold of source {} epoch {} is full ({} samples): the ones after "
            "it are ignored",
            config.id, source_id, held.epoch(), held.size());
      }
    }
    if (!tracker.accept(source_id, sample.epoch(), sample.seq(), writer, sample_writer_matched)) {
      return;
    }
    publish_answer(answerer.answer(sample, published_before_start));
    last_utc_s = sample.utc_s();
    keeper.answered();
  };
  const auto on_sample = [&](const ContactSampleMsg& sample, const auto& info) {
    const std::string source_id = sample.source_id().to_string();
    loss_watch.on_sample(source_id, taken_at);
    if (interrupted) return;
    if (pending && (options_.source_id.empty() || source_id == options_.source_id)) {
      decide(sample);
    }
    answer_sample(sample, dds::writer_of(info), from_history(info));
  };
  // The held epoch starts once the writer of the stream before it is gone (unmatched: a clean
  // stop at once, a death within the lease); its samples are answered first, in order.
  const auto release_held_epoch = [&] {
    if (held.empty() || interrupted ||
        !tracker.starts_new_epoch(held.source_id(), held.epoch(), held.writer(),
                                  sample_writer_matched)) {
      return;
    }
    spdlog::info(
        "{}: the writer of source {} epoch {} is gone: answering the {} held samples "
        "of epoch {}",
        config.id, tracker.source_id(), tracker.epoch(), held.size(), held.epoch());
    for (const auto& h : held.release()) answer_sample(h.sample, h.writer, h.from_history);
  };

  publish_status(false);
  auto next_status = Clock::now() + config::milliseconds_from_seconds(options_.status_period_s);
  auto next_progress = Clock::now() + config::milliseconds_from_seconds(options_.progress_period_s);
  std::uint64_t received_at_progress = 0;
  bool source_lost = false;
  while (!stop_requested()) {
    waiter.wait(std::chrono::milliseconds(100));
    sources.take(on_source_status);
    taken_at = Clock::now();
    release_held_epoch();
    while (samples.take(on_sample, kMaxTake) >= kMaxTake && !stop_requested()) {
      flush_answers();
      taken_at = Clock::now();
      if (taken_at >= next_status) break;
    }
    const auto now = Clock::now();
    // In real time a round takes one sample, so out of contact each round's batch would be one
    // skipped sample. A batch holding only a skipped run is let grow for up to kSkipRunHold, so a
    // run goes out as one record; an estimate, a full batch, a new stream or the end sends it at
    // once, and so does a checkpoint due now (a checkpoint never covers an unpublished answer).
    if (answers.only_a_skipped_run() && !keeper.due(now)) {
      if (!run_held_since) run_held_since = now;
      if (now - *run_held_since >= kSkipRunHold) flush_answers();
    } else {
      flush_answers();
    }
    // An interrupted write left an update whose estimate was never published: the checkpoint
    // before it is the one to resume from (that sample is then answered again).
    if (!interrupted) keeper.maybe_save(answerer.estimator(), position(), now);
    if (now >= next_status) {
      publish_status(false);
      next_status = now + config::milliseconds_from_seconds(options_.status_period_s);
    }
    if (now >= next_progress && tracker.received() != received_at_progress) {
      const auto& last = answerer.last();
      spdlog::info("{}: {} samples ({:.0f}/s), h {:.5g}, b {:.4g}, n {:.4g}, {}", config.id,
                   tracker.received(),
                   (tracker.received() - received_at_progress) / options_.progress_period_s,
                   last.stiffness, last.damping, last.exponent,
                   estimation::describe_flags(last.flags));
      received_at_progress = tracker.received();
      next_progress = now + config::milliseconds_from_seconds(options_.progress_period_s);
    }
    if (options_.exit_when_finished && tracker.complete()) break;
    loss_watch.check(tracker.source_id(), now);
    if (options_.exit_when_finished &&
        loss_watch.gave_up(tracker.source_id(), samples.matched_writers() > 0, now)) {
      source_lost = true;
      spdlog::warn(
          "{}: giving up on source {}: nothing heard for {} s and no FINISHED; exiting "
          "with code {} (stream incomplete)",
          config.id, tracker.source_id(), loss_watch.grace().count() / 1000.0, kExitSourceLost);
      break;
    }
  }

  const bool complete = tracker.complete();
  flush_answers();
  if (!interrupted) keeper.save_final(answerer.estimator(), position());
  dds::AckDeadline deadline(config::milliseconds_from_seconds(options_.ack_timeout_s),
                            config::milliseconds_from_seconds(options_.stop_ack_timeout_s),
                            [this] { return stop_requested(); });
  if (!estimates.wait_for_acknowledgments(deadline)) {
    spdlog::warn("{}: not every estimate was acknowledged in time", config.id);
  }
  publish_status(complete);
  if (!status.wait_for_acknowledgments(deadline)) {
    spdlog::warn("{}: the final status was not acknowledged in time", config.id);
  }
  const auto& counters = answerer.estimator().counters();
  spdlog::info(
      "{}: {} {}: {} samples answered (first seq {}), {} updates, {} skipped, {} rejected, "
      "{} repaired, {} missing, {} answered before a restart, {} flagged resumed, {} checkpoint(s) "
      "written{} (mean {:.2f} ms)",
      config.id, complete ? "stream complete" : (source_lost ? "source lost" : "stopped"),
      tracker.source_id().empty() ? std::string("(no source)") : tracker.source_id(),
      tracker.received(),
      tracker.first_seq() ? std::to_string(*tracker.first_seq()) : std::string("-"),
      counters.updates, counters.skipped + answerer.skipped_outside_contact(), counters.rejected,
      counters.repaired, tracker.missed(), tracker.already_answered(), answerer.resumed_estimates(),
      keeper.saves(), keeper.enabled() ? " to " + keeper.path() : std::string(" (checkpoints off)"),
      keeper.mean_save_ms());
  if (!held.empty()) {
    spdlog::warn(
        "{}: {} held sample(s) of source {} epoch {} were never answered: the writer of "
        "epoch {} was still matched",
        config.id, held.size(), held.source_id(), held.epoch(), tracker.epoch());
  }
  if (tracker.refused() > 0) {
    spdlog::warn(
        "{}: refused {} sample(s) or FINISHED status(es) not from the stream's own writer "
        "or with impossible seqs or totals",
        config.id, tracker.refused());
  }
  return source_lost ? kExitSourceLost : 0;
}

}  // namespace grindid::estimator
