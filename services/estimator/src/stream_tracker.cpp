#include "stream_tracker.hpp"

#include <spdlog/spdlog.h>

namespace grindid::estimator {

StreamTracker::StreamTracker(std::string source_id) : source_id_(std::move(source_id)) {}

bool StreamTracker::starts_new_epoch(const std::string& source_id, std::uint64_t epoch) const {
  return epoch_ && source_id == source_id_ && epoch != *epoch_ && !ended_epochs_.count(epoch);
}

void StreamTracker::start_epoch(std::uint64_t epoch) {
  if (epoch_) ended_epochs_.insert(*epoch_);
  epoch_ = epoch;
  first_seq_.reset();
  next_seq_ = 0;
  received_ = 0;
  missed_ = 0;
  out_of_order_ = 0;
  resumed_through_.reset();
  already_answered_ = 0;
}

void StreamTracker::ignore(const std::string& source_id, std::uint64_t epoch, const char* why) {
  // One estimator state per stream: mixing two streams would corrupt it.
  if (ignored_++ % 1000 == 0) {
    spdlog::warn(
        "ignoring samples of source {} epoch {} ({}; following {} epoch {}; {} ignored "
        "so far)",
        source_id, epoch, why, source_id_, this->epoch(), ignored_);
  }
}

bool StreamTracker::accept(const std::string& source_id, std::uint64_t epoch, std::uint64_t seq) {
  if (source_id_.empty()) {
    source_id_ = source_id;
    spdlog::info("following source {}", source_id_);
  }
  if (source_id != source_id_) {
    ignore(source_id, epoch, "another source");
    return false;
  }
  if (!epoch_) {
    epoch_ = epoch;
    spdlog::info("following source {} epoch {}", source_id_, epoch);
  }
  if (epoch != *epoch_) {
    ignore(source_id, epoch, "an epoch that ended");
    return false;
  }
  if (resumed_through_ && seq <= *resumed_through_) {
    // The durable history replays what was answered before the restart: one line, then counted.
    if (already_answered_++ == 0) {
      spdlog::info("skipping the samples of {} up to seq {}: answered before the restart",
                   source_id_, *resumed_through_);
    }
    return false;
  }
  if (!first_seq_) {
    first_seq_ = seq;
    next_seq_ = seq;
    if (seq > 0) spdlog::info("joined {} at seq {}", source_id_, seq);
  }
  if (seq > next_seq_) {
    missed_ += seq - next_seq_;
    spdlog::warn("seq gap in {}: expected {}, got {} ({} sample(s) missing, {} in total)",
                 source_id_, next_seq_, seq, seq - next_seq_, missed_);
  } else if (seq < next_seq_) {
    ++out_of_order_;
    spdlog::warn("seq {} of {} arrived after {} (out of order or repeated, {} so far)", seq,
                 source_id_, next_seq_ - 1, out_of_order_);
  }
  if (seq >= next_seq_) next_seq_ = seq + 1;
  ++received_;
  return true;
}

void StreamTracker::resume(const checkpoint::StreamPosition& position) {
  source_id_ = position.source_id;
  epoch_ = position.epoch;
  first_seq_ = position.first_seq;
  next_seq_ = position.last_seq + 1;
  received_ = position.received;
  missed_ = position.missed;
  resumed_through_ = position.last_seq;
}

checkpoint::StreamPosition StreamTracker::position() const {
  checkpoint::StreamPosition p;
  p.source_id = source_id_;
  p.epoch = epoch();
  p.first_seq = first_seq_.value_or(0);
  p.last_seq = next_seq_ > 0 ? next_seq_ - 1 : 0;
  p.received = received_;
  p.missed = missed_;
  return p;
}

void StreamTracker::on_finished(const std::string& source_id, std::uint64_t epoch,
                                std::uint64_t samples_published) {
  const auto [it, inserted] =
      finished_totals_.emplace(std::pair(source_id, epoch), samples_published);
  if (inserted || it->second != samples_published) {
    it->second = samples_published;
    spdlog::info("source {} epoch {} finished with {} samples", source_id, epoch,
                 samples_published);
  }
}

std::optional<std::uint64_t> StreamTracker::total() const {
  if (source_id_.empty() || !epoch_) return std::nullopt;
  const auto found = finished_totals_.find(std::pair(source_id_, *epoch_));
  if (found == finished_totals_.end()) return std::nullopt;
  return found->second;
}

bool StreamTracker::source_finished() const {
  return total().has_value();
}

bool StreamTracker::complete() const {
  const auto n = total();
  return n && first_seq_ && next_seq_ >= *n;
}

}  // namespace grindid::estimator
