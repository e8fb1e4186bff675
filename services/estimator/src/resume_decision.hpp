// Whether a restarted estimator resumes from its checkpoint, decided on the first sample it
// receives of the stream it follows:
//  * another source than the checkpoint's, or another epoch of it (the source restarted): start
//    fresh;
//  * a seq after the checkpointed one, by at most kMaxResumeGap: resume (the samples in between
//    were missed while it was down and are counted missing);
//  * a seq at or before the checkpointed one: resume if the sample is older than the last one
//    answered (utc_s at or before the checkpoint's, or either unknown): it is the durable
//    history of the same stream, whose samples up to the checkpointed seq were answered before
//    the restart and are skipped, not answered again. A sample newer than the checkpoint with
//    such a seq is a new stream of the same source (restarted from seq 0): start fresh.
#pragma once

#include <cstdint>
#include <string>

#include "grindid/checkpoint/checkpoint.hpp"

namespace grindid::estimator {

// ~34 min at 512 Hz: a larger jump is another stream, not an outage.
inline constexpr std::uint64_t kMaxResumeGap = std::uint64_t{1} << 20;

struct ResumeDecision {
  bool resume = false;
  std::string reason;  // why not, for the log (empty when resuming)
};

ResumeDecision decide_resume(const checkpoint::StreamPosition& checkpointed,
                             const std::string& source_id, std::uint64_t epoch, std::uint64_t seq,
                             double utc_s);

}  // namespace grindid::estimator
