#include "logger_app.hpp"

#include <spdlog/spdlog.h>

#include <thread>

#include "grindid/app/stop_signal.hpp"
#include "grindid/dds/error.hpp"
#include "grindid/store/utc_clock.hpp"
#include "owner_names.hpp"
#include "row_conversion.hpp"

namespace grindid::logger {
namespace {

// Takes per reader per round, so one busy topic cannot starve the others for long. Large: what a
// round leaves in a reader's history costs Fast DDS a linear search per arriving fragment (1 M
// samples at --speed 0: 4096 gave 54 k rows/s and lost estimates, 65536 gave 85 k rows/s).
constexpr std::size_t kTakeBatch = 65536;
// Duplicates are logged one by one up to this many, then every kDuplicateLogEvery-th.
constexpr std::uint64_t kDuplicatesLoggedOneByOne = 10;
constexpr std::uint64_t kDuplicateLogEvery = 1000;
// How often the store thread looks up from an empty queue (batch age, back-off, progress line).
constexpr std::chrono::milliseconds kStoreWake{50};
// How long the DDS thread waits for room in a full queue before it checks the sources again.
constexpr std::chrono::milliseconds kRoomWait{100};

// A bounded id of a received sample, without a copy.
template <class FixedString>
std::string_view view_of(const FixedString& id) {
  return {id.c_str(), id.size()};
}

dds::ParticipantOptions participant_options(const LoggerConfig& config, int domain_id) {
  dds::ParticipantOptions options;
  options.domain_id = domain_id;
  if (!config.dds.participant_profile.empty()) options.profile = config.dds.participant_profile;
  options.name = "grindid-logger";
  return options;
}

}  // namespace

LoggerApp::LoggerApp(const LoggerConfig& config, int domain_id)
    : config_(config),
      writer_(std::make_unique<store::RecordWriter>(
          config.db_path, store::RunStart{domain_id, "", describe(config)}, config.writer,
          [this](const store::Duplicate& d) { on_duplicate(d); },
          [this](const store::StorageFault& f) { storage_alarm_.on_fault(f); })),
      participant_(participant_options(config, domain_id)),
      progress_(config.progress_interval) {
  samples_ = std::make_unique<dds::ContactSampleReader>(participant_, dds::kSamplesReaderProfile);
  estimates_ = std::make_unique<dds::EstimateReader>(participant_, dds::kEstimatesReaderProfile);
  estimator_status_ = std::make_unique<dds::TypedReader<dds::EstimatorStatusMsg>>(
      participant_, dds::kEstimatorStatusReaderProfile);
  source_status_ = std::make_unique<dds::TypedReader<dds::SourceStatusMsg>>(
      participant_, dds::kSourceStatusReaderProfile);
  truth_ = std::make_unique<dds::TypedReader<dds::SimTruthMsg>>(participant_,
                                                                dds::kSimTruthReaderProfile);
  // TRANSIENT_LOCAL: a logger started after the advisor still gets the advisories it keeps.
  // Under DDS-Security a permissions grant from before the advisor existed refuses this reader;
  // the logger then records everything else and says so rather than not starting at all.
  try {
    advisories_ = std::make_unique<dds::TypedReader<dds::AdvisoryMsg>>(
        participant_, dds::kAdvisoriesReaderProfile);
  } catch (const dds::DdsError& error) {
    spdlog::warn("advisories are NOT recorded: {}", error.what());
  }
  waiter_.watch(samples_->get());
  waiter_.watch(estimates_->get());
  waiter_.watch(estimator_status_->get());
  waiter_.watch(source_status_->get());
  waiter_.watch(truth_->get());
  if (advisories_) waiter_.watch(advisories_->get());
  spdlog::info("recording domain {} into {} (run {})", domain_id, writer_->path(),
               writer_->run_id());
  if (const auto crashed = writer_->crashed_runs_closed(); crashed > 0) {
    spdlog::warn("{} earlier run(s) in {} were never closed (their logger died): marked crashed",
                 crashed, writer_->path());
  }
}

LoggerApp::~LoggerApp() = default;

int LoggerApp::run(const app::StopSignal* signal) {
  std::thread store_thread([this] { store_rows(); });
  // Whatever ends the DDS side, an exception too, ends the store thread once it wrote the queue.
  struct StoreThreadJoiner {
    RowQueue& queue;
    std::thread& thread;
    ~StoreThreadJoiner() {
      queue.close();
      if (thread.joinable()) thread.join();
    }
  } joiner{queue_, store_thread};
  while (!stop_requested_.load() && !(signal && signal->requested())) {
    // A full queue: the store is behind. Take nothing (the KEEP_ALL readers hold the rest) but
    // keep watching the sources.
    if (queue_.wait_for_room(kRoomWait)) {
      waiter_.wait(std::chrono::milliseconds(100));
      take_all();
    }
    check_sources();
    send_rows();
  }
  spdlog::info("stopping: draining the readers");
  drain();
  queue_.close();
  store_thread.join();
  if (store_error_) std::rethrow_exception(store_error_);
  progress_.log_final(writer_->counters(), lost(), advisory_filter_.refused());
  if (origin_filter_.foreign() + origin_filter_.implausible() > 0) {
    spdlog::warn(
        "refused {} row(s) from writers that do not own their stream and {} with "
        "implausible seqs: not stored",
        origin_filter_.foreign(), origin_filter_.implausible());
  }
  if (const auto held = held_samples_.size() + held_estimates_.size() + held_skips_.size();
      held > 0) {
    spdlog::warn(
        "{} row(s) from a new participant were still held at the stop, their stream's owner "
        "still matched: not stored",
        held);
  }
  if (const auto full =
          held_samples_.overflowed() + held_estimates_.overflowed() + held_skips_.overflowed();
      full > 0) {
    spdlog::warn("{} row(s) did not fit the hold for a stream's new participant: refused", full);
  }
  if (const auto refused = advisory_filter_.refused(); refused > 0) {
    spdlog::warn("refused {} advisory(ies) no advisor sends (see above): not stored", refused);
  }
  if (lost() > 0) spdlog::warn("the middleware reported {} lost samples", lost());
  spdlog::info("run {} closed in {}", writer_->run_id(), writer_->path());
  return 0;
}

void LoggerApp::stop() {
  stop_requested_.store(true);
  waiter_.wake();
}

void LoggerApp::send_rows() {
  lost_seen_.store(lost());
  advisories_refused_seen_.store(advisory_filter_.refused());
  queue_.push(outbox_);
}

void LoggerApp::store_rows() {
  try {
    RowQueue::Chunks chunks;
    while (queue_.pop(chunks, kStoreWake)) {
      for (const auto& rows : chunks) {
        for (const auto& row : rows) std::visit([&](const auto& r) { writer_->add(r); }, row);
      }
      writer_->flush_if_due();
      progress_.maybe_log(writer_->counters(), lost_seen_.load(), writer_->pending_rows(),
                          advisories_refused_seen_.load());
    }
    commit_before_close();
    writer_->close();
  } catch (...) {
    // A store error that is not transient: run() rethrows it once the DDS thread has stopped.
    store_error_ = std::current_exception();
    queue_.abandon();
    stop();
  }
}

std::size_t LoggerApp::take_all() {
  auto& rows = outbox_;
  std::size_t taken = 0;
  const auto now = dds::SourceWatchdog::Clock::now();
  const auto sample_writer_matched = [this](const dds::WriterId& w) {
    return samples_->writer_matched(w);
  };
  const auto estimate_writer_matched = [this](const dds::WriterId& w) {
    return estimates_->writer_matched(w);
  };
  const auto status_writer_matched = [this](const dds::WriterId& w) {
    return estimator_status_->writer_matched(w);
  };
  // The names of the stream being taken (owner_names.hpp). What a stream's samples tell the
  // watchdogs is noted once per stream per round: `now` is the round's anyway.
  SourceNames sample_names;
  bool sample_stream_noted = false;
  const auto names_of_sample = [&](const dds::ContactSampleMsg& m) -> const SourceNames& {
    if (sample_names.update(view_of(m.source_id()), m.epoch())) sample_stream_noted = false;
    return sample_names;
  };
  const auto store_sample = [&](const dds::ContactSampleMsg& m, const dds::WriterId& from) {
    const auto& names = names_of_sample(m);
    if (origin_filter_.admit("sample", names.owner(), names.owner(), m.seq(), from,
                             sample_writer_matched) != Refusal::kNone) {
      return;
    }
    if (!sample_stream_noted) {
      source_watchdog_.on_sample(names.source_id(), now);
      follower_watch_.on_source(names.source_id(), now);
      current_epochs_[names.source_id()] = names.epoch();
      sample_stream_noted = true;
    }
    rows.emplace_back(to_row(m));
  };
  EstimateNames estimate_names;
  const auto names_of_estimate = [&](const dds::EstimateMsg& m) -> const EstimateNames& {
    estimate_names.update(view_of(m.estimator_id()), view_of(m.source_id()), m.epoch());
    return estimate_names;
  };
  const auto store_estimate = [&](const dds::EstimateMsg& m, const dds::WriterId& from) {
    const auto& names = names_of_estimate(m);
    if (origin_filter_.admit("estimate", names.owner(), names.stream(), m.seq(), from,
                             estimate_writer_matched) != Refusal::kNone) {
      return;
    }
    rows.emplace_back(to_row(m));
  };
  // A skipped run is one estimator's answer to a run of seqs of the stream, owned as its
  // estimates are; its first seq is the one checked.
  const auto names_of_skip = [&](const store::SkipRow& row) -> const EstimateNames& {
    estimate_names.update(row.estimator_id, row.source_id, row.epoch);
    return estimate_names;
  };
  const auto store_skip = [&](const store::SkipRow& row, const dds::WriterId& from) {
    const auto& names = names_of_skip(row);
    if (origin_filter_.admit("skipped run", names.owner(), names.stream(), row.first_seq, from,
                             estimate_writer_matched) != Refusal::kNone) {
      return;
    }
    rows.emplace_back(row);
  };
  // Held rows first, so that a stream's rows keep their order.
  held_samples_.release(
      now,
      [&](const auto& e) {
        return origin_filter_.waits_for_owner(names_of_sample(e.msg).owner(), e.writer,
                                              sample_writer_matched);
      },
      [&](const auto& e) { store_sample(e.msg, e.writer); });
  held_estimates_.release(
      now,
      [&](const auto& e) {
        return origin_filter_.waits_for_owner(names_of_estimate(e.msg).owner(), e.writer,
                                              estimate_writer_matched);
      },
      [&](const auto& e) { store_estimate(e.msg, e.writer); });
  held_skips_.release(
      now,
      [&](const auto& e) {
        return origin_filter_.waits_for_owner(names_of_skip(e.msg).owner(), e.writer,
                                              estimate_writer_matched);
      },
      [&](const auto& e) { store_skip(e.msg, e.writer); });
  taken += samples_->take(
      [&](const auto& m, const auto& info) {
        const auto from = dds::writer_of(info);
        if (origin_filter_.waits_for_owner(names_of_sample(m).owner(), from,
                                           sample_writer_matched) &&
            held_samples_.hold(m, from, now)) {
          return;
        }
        store_sample(m, from);
      },
      kTakeBatch);
  taken += estimates_->take(
      [&](const auto& m, const auto& info) {
        const auto from = dds::writer_of(info);
        if (origin_filter_.waits_for_owner(names_of_estimate(m).owner(), from,
                                           estimate_writer_matched) &&
            held_estimates_.hold(m, from, now)) {
          return;
        }
        store_estimate(m, from);
      },
      [&](const dds::EstimateBatchMsg& batch, const dds::SkippedRunMsg& run, const auto& info) {
        const auto from = dds::writer_of(info);
        auto row = to_row(batch, run);
        if (origin_filter_.waits_for_owner(names_of_skip(row).owner(), from,
                                           estimate_writer_matched) &&
            held_skips_.hold(row, from, now)) {
          return;
        }
        store_skip(row, from);
      },
      kTakeBatch);
  taken += estimator_status_->take([&](const auto& m, const auto& info) {
    const std::string estimator_id = m.estimator_id().to_string();
    if (origin_filter_.admit("estimator status", estimator_owner(estimator_id),
                             dds::writer_of(info), status_writer_matched) != Refusal::kNone) {
      return;
    }
    follower_watch_.on_estimator(estimator_id, m.source_id().to_string(), now);
    auto row = to_row(m);
    row.received_utc = store::utc_now_iso8601();  // on arrival, not when the store thread adds it
    rows.emplace_back(std::move(row));
  });
  taken += truth_->take([&](const auto& m, const auto& info) {
    if (!origin_filter_.speaks_for("truth", source_owner(m.source_id().to_string(), m.epoch()),
                                   dds::writer_of(info))) {
      return;
    }
    rows.emplace_back(to_row(m));
  });
  taken += source_status_->take([&](const auto& m, const auto& info) {
    if (!origin_filter_.speaks_for("source status",
                                   source_owner(m.source_id().to_string(), m.epoch()),
                                   dds::writer_of(info))) {
      return;
    }
    on_source_status(m);
  });
  // From grindid-advisor, which owns no stream: checked for what no advisor sends, not for origin.
  if (advisories_) {
    taken += advisories_->take([&](const auto& m, const auto&) {
      auto row = to_row(m);
      row.received_utc = store::utc_now_iso8601();
      if (advisory_filter_.admit(row)) rows.emplace_back(std::move(row));
    });
  }
  return taken;
}

void LoggerApp::drain() {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  auto last_data = started;
  std::size_t drained = 0;
  while (Clock::now() - last_data < config_.drain_quiet) {
    if (Clock::now() - started > config_.drain_timeout) {
      spdlog::warn("drain timeout: data was still arriving after {} ms",
                   config_.drain_timeout.count());
      break;
    }
    // The store is behind: the readers may still hold rows, so this is not quiet.
    if (!queue_.wait_for_room(std::chrono::milliseconds(20))) {
      last_data = Clock::now();
      continue;
    }
    const auto taken = take_all();
    send_rows();
    if (taken > 0) {
      drained += taken;
      last_data = Clock::now();
    } else {
      waiter_.wait(std::chrono::milliseconds(20));
    }
  }
  spdlog::info("drained {} samples after the stop request", drained);
}

void LoggerApp::on_duplicate(const store::Duplicate& duplicate) {
  if (duplicate.total <= kDuplicatesLoggedOneByOne || duplicate.total % kDuplicateLogEvery == 0) {
    spdlog::warn("duplicate ignored in {}: {} ({} so far)", duplicate.table, duplicate.key,
                 duplicate.total);
  }
}

void LoggerApp::commit_before_close() {
  // A full disk may be freed while we stop: keep retrying (with the writer's back-off) a while
  // before close() gives up on what is still retained.
  using Clock = std::chrono::steady_clock;
  if (!writer_->failing()) return;
  const auto deadline = Clock::now() + config_.final_commit_timeout;
  spdlog::warn("storage failing at stop: retrying the {} retained rows for up to {} ms",
               writer_->pending_rows(), config_.final_commit_timeout.count());
  while (writer_->failing() && Clock::now() < deadline) {
    writer_->flush_if_due();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void LoggerApp::on_source_status(const dds::SourceStatusMsg& status) {
  const bool finished = status.state() == dds::msg::SourceState_::SOURCE_FINISHED;
  const std::string source_id = status.source_id().to_string();
  source_watchdog_.on_status(source_id, finished, status.samples_published(),
                             dds::SourceWatchdog::Clock::now());
  source_kinds_[source_id] = status.source_kind().to_string();
  current_epochs_[source_id] = status.epoch();
  const int state = static_cast<int>(status.state());
  auto [it, inserted] = source_states_.emplace(std::pair(source_id, status.epoch()), state);
  if (!inserted && it->second == state) return;
  it->second = state;
  if (finished) {
    follower_watch_.on_source_finished(source_id);
    spdlog::info("source {} finished: {} samples published (epoch {})", source_id,
                 status.samples_published(), status.epoch());
  } else {
    spdlog::info("source {} ({}) running (epoch {})", source_id, status.source_kind().c_str(),
                 status.epoch());
  }
  record_source_state(
      source_id, status.epoch(),
      dds::to_string(finished ? dds::SourceLiveness::kFinished : dds::SourceLiveness::kRunning),
      "status", status.samples_published(), store::kMissing, status.queue_overflows());
}

void LoggerApp::check_sources() {
  for (const auto& change : follower_watch_.check(dds::SourceWatchdog::Clock::now())) {
    if (change.unfollowed) {
      spdlog::warn("{}", change.message);
    } else {
      spdlog::info("{}", change.message);
    }
  }
  for (const auto& change : source_watchdog_.check(dds::SourceWatchdog::Clock::now())) {
    if (dds::is_alarm(change)) {
      spdlog::warn("{}", dds::describe(change));
    } else {
      spdlog::info("{}", dds::describe(change));
    }
    const double quiet_s = std::chrono::duration<double>(change.quiet_for).count();
    const auto epoch = current_epochs_.find(change.source_id);
    record_source_state(change.source_id, epoch == current_epochs_.end() ? 0 : epoch->second,
                        dds::to_string(change.to), "watchdog", change.samples_published, quiet_s);
  }
}

void LoggerApp::record_source_state(const std::string& source_id, std::uint64_t epoch,
                                    const std::string& state, const char* origin,
                                    std::optional<std::uint64_t> samples_published, double quiet_s,
                                    std::optional<std::uint64_t> queue_overflows) {
  store::SourceStatusRow row;
  row.source_id = source_id;
  row.epoch = epoch;
  row.queue_overflows = queue_overflows;
  if (const auto kind = source_kinds_.find(source_id); kind != source_kinds_.end()) {
    row.source_kind = kind->second;
  }
  row.state = state;
  row.origin = origin;
  row.samples_published = samples_published;
  row.quiet_s = quiet_s;
  row.received_utc = store::utc_now_iso8601();
  outbox_.emplace_back(std::move(row));
}

std::uint64_t LoggerApp::lost() const {
  return samples_->lost() + estimates_->lost() + estimator_status_->lost() +
         source_status_->lost() + truth_->lost() + (advisories_ ? advisories_->lost() : 0);
}

}  // namespace grindid::logger
