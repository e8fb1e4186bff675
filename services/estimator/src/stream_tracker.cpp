#include "stream_tracker.hpp"

#include <spdlog/spdlog.h>

namespace grindid::estimator {

StreamTracker::StreamTracker(std::string source_id) : source_id_(std::move(source_id)) {}

void StreamTracker::follow_epoch(std::uint64_t epoch) {
  epoch_ = epoch;
  stream_key_ = source_id_ + " epoch " + std::to_string(epoch);
}

bool StreamTracker::starts_new_epoch(const std::string& source_id, std::uint64_t epoch,
                                     const dds::WriterId& writer,
                                     const dds::StreamOrigins::StillMatched& matched) const {
  if (!epoch_ || source_id != source_id_ || epoch == *epoch_ || ended_epochs_.count(epoch)) {
    return false;
  }
  // A restarted source is a new participant, but its predecessor is gone (the lease unmatched
  // it within 2 s of a death; a clean stop unmatches at once). Another participant starting an
  // epoch while the stream's writer still publishes is not the source.
  const auto owner = origins_.owner(stream_key_);
  if (owner && *owner != dds::participant_of(writer) &&
      origins_.owner_alive(stream_key_, matched)) {
    return false;
  }
  return true;
}

void StreamTracker::start_epoch(std::uint64_t epoch) {
  if (epoch_) ended_epochs_.insert(*epoch_);
  follow_epoch(epoch);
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

void StreamTracker::refuse(const std::string& source_id, std::uint64_t epoch, const char* why) {
  ++refused_;
  ignore(source_id, epoch, why);
}

bool StreamTracker::accept(const std::string& source_id, std::uint64_t epoch, std::uint64_t seq,
                           const dds::WriterId& writer,
                           const dds::StreamOrigins::StillMatched& matched) {
  if (source_id_.empty()) {
    source_id_ = source_id;
    spdlog::info("following source {}", source_id_);
  }
  if (source_id != source_id_) {
    ignore(source_id, epoch, "another source");
    return false;
  }
  if (!epoch_) {
    follow_epoch(epoch);
    spdlog::info("following source {} epoch {}", source_id_, epoch);
  }
  if (epoch != *epoch_) {
    ignore(source_id, epoch,
           ended_epochs_.count(epoch) ? "an epoch that ended"
                                      : "an epoch its stream's writer did not start");
    return false;
  }
  if (!dds::plausible_seq(first_seq_ ? std::optional(next_seq_ - 1) : std::nullopt, seq)) {
    refuse(source_id, epoch, "a seq no stream has");
    return false;
  }
  if (origins_.on_sample(stream_key_, writer, matched) == dds::Origin::kForeign) {
    refuse(source_id, epoch, "a participant that does not publish this stream");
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
  follow_epoch(position.epoch);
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
                                std::uint64_t samples_published, const dds::ParticipantId& from) {
  if (source_id == source_id_ && epoch_ && epoch == *epoch_) {
    const auto owner = origins_.owner(stream_key_);
    if (owner && *owner != from) {
      refuse(source_id, epoch, "a FINISHED from a participant that does not publish the stream");
      return;
    }
    if (first_seq_ && samples_published < next_seq_) {
      refuse(source_id, epoch, "a FINISHED with fewer samples than the stream delivered");
      return;
    }
  }
  const auto [it, inserted] =
      finished_totals_.emplace(std::tuple(source_id, epoch, from), samples_published);
  if (inserted || it->second != samples_published) {
    it->second = samples_published;
    spdlog::info("source {} epoch {} finished with {} samples", source_id, epoch,
                 samples_published);
  }
}

std::optional<std::uint64_t> StreamTracker::total() const {
  if (source_id_.empty() || !epoch_) return std::nullopt;
  const auto owner = origins_.owner(stream_key_);
  if (!owner) return std::nullopt;  // no sample yet: nobody is known to speak for the stream
  const auto found = finished_totals_.find(std::tuple(source_id_, *epoch_, *owner));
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
