#include "grindid/netft/rdt_sequence_tracker.hpp"

namespace grindid::netft {

SequenceVerdict RdtSequenceTracker::classify(std::uint32_t rdt_sequence) {
  last_gap_ = 0;
  if (!started_) {
    started_ = true;
    first_ = highest_ = rdt_sequence;
    seen_ = 1;
    ++counts_.next;
    return SequenceVerdict::kNext;
  }
  // Serial-number arithmetic: the signed distance survives the 2^32 wrap.
  const auto ahead = static_cast<std::int32_t>(rdt_sequence - highest_);
  if (ahead > 0) {
    const auto step = static_cast<std::uint32_t>(ahead);
    last_gap_ = step - 1;
    counts_.lost += last_gap_;
    seen_ = step >= 64 ? 0 : seen_ << step;
    seen_ |= 1;
    highest_ = rdt_sequence;
    ++counts_.next;
    return SequenceVerdict::kNext;
  }
  const auto behind = static_cast<std::uint32_t>(-static_cast<std::int64_t>(ahead));
  // Before the first arrival nothing was counted lost, so an older number cannot be late.
  if (behind >= kWindow || behind > highest_ - first_) {
    ++counts_.too_old;
    return SequenceVerdict::kTooOld;
  }
  const std::uint64_t bit = std::uint64_t{1} << behind;
  if (seen_ & bit) {
    ++counts_.duplicates;
    return SequenceVerdict::kDuplicate;
  }
  seen_ |= bit;
  --counts_.lost;  // it was counted lost when a later number skipped it
  ++counts_.late;
  return SequenceVerdict::kLate;
}

void RdtSequenceTracker::reset() {
  started_ = false;
  first_ = highest_ = 0;
  seen_ = 0;
  last_gap_ = 0;
}

}  // namespace grindid::netft
