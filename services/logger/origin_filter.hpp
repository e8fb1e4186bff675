// What the logger refuses to store: rows of a stream from anyone but the participant that owns
// it (dds/stream_origin.hpp), and seqs no real stream can have. A refused row is counted and
// logged now and then (never one line per row), so a forger can neither overwrite a real row
// (rows are stored once per key: the first would win) nor flood the log.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "grindid/dds/stream_origin.hpp"

namespace grindid::logger {

// The owner names: a source's stream (source_id, epoch), an estimator.
std::string source_owner(const std::string& source_id, std::uint64_t epoch);
std::string estimator_owner(const std::string& estimator_id);

enum class Refusal { kNone, kForeign, kImplausibleSeq };

// Owners are named by the caller: a source's stream ("source cell-1 ...") owns its samples,
// truth and status; an estimator ("estimator ukf") owns its estimates and its status.
class OriginFilter {
 public:
  // A row of owner from writer; the first admitted row binds owner to the writer's
  // participant.
  Refusal admit(const std::string& what, const std::string& owner, const dds::WriterId& writer,
                const dds::StreamOrigins::StillMatched& matched);
  // The same for a row with a seq in stream (the seq's own sequence, e.g. one estimator's
  // answers to one source), refused first when the seq is implausible.
  Refusal admit(const std::string& what, const std::string& owner, const std::string& stream,
                std::uint64_t seq, const dds::WriterId& writer,
                const dds::StreamOrigins::StillMatched& matched);
  // A row about owner that may not bind it (a source's status or truth: only its samples
  // decide who the source is): true from the owner's participant, or while owner has none.
  bool speaks_for(const std::string& what, const std::string& owner, const dds::WriterId& writer);

  // Whether a row of owner from writer would be refused only because the owner's writer is
  // still matched (another participant, owner alive): held_rows.hpp may hold it until it is not.
  bool waits_for_owner(const std::string& owner, const dds::WriterId& writer,
                       const dds::StreamOrigins::StillMatched& matched) const {
    const auto participant = origins_.owner(owner);
    return participant && *participant != dds::participant_of(writer) &&
           origins_.owner_alive(owner, matched);
  }

  std::uint64_t foreign() const { return foreign_; }
  std::uint64_t implausible() const { return implausible_; }

 private:
  void warn(const char* reason, const std::string& what, const std::string& stream,
            const std::string& detail, std::uint64_t count);

  dds::StreamOrigins origins_;
  std::map<std::string, std::uint64_t> last_seq_;
  std::uint64_t foreign_ = 0;
  std::uint64_t implausible_ = 0;
};

}  // namespace grindid::logger
