#include "resume_decision.hpp"

#include <cmath>

namespace grindid::estimator {

ResumeDecision decide_resume(const checkpoint::StreamPosition& checkpointed,
                             const std::string& source_id, std::uint64_t epoch, std::uint64_t seq,
                             double utc_s) {
  if (source_id != checkpointed.source_id) {
    return {false, "it is of source " + checkpointed.source_id + ", the stream is " + source_id};
  }
  if (epoch != checkpointed.epoch) {
    return {false, "it is of epoch " + std::to_string(checkpointed.epoch) + " of " + source_id +
                       ", the stream is epoch " + std::to_string(epoch) + ": the source restarted"};
  }
  const std::uint64_t last = checkpointed.last_seq;
  if (seq > last) {
    if (seq - last > kMaxResumeGap) {
      return {false, "the stream is at seq " + std::to_string(seq) + ", " +
                         std::to_string(seq - last) + " after the checkpointed seq " +
                         std::to_string(last) + ": another stream, not an outage"};
    }
    return {true, ""};
  }
  const bool unknown = std::isnan(utc_s) || std::isnan(checkpointed.last_utc_s);
  if (unknown || utc_s <= checkpointed.last_utc_s) return {true, ""};
  return {false, "the first sample (seq " + std::to_string(seq) +
                     ") is at or before the checkpointed seq " + std::to_string(last) +
                     " but newer than it: the source restarted its stream"};
}

}  // namespace grindid::estimator
