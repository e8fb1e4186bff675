// Follows one source's sample stream: which source (the first seen, unless one was named), which
// epoch of it (a stream is (source_id, epoch): a restarted source is a new epoch), seq gaps
// (logged and counted, never silent), and whether the stream is complete (FINISHED of that epoch
// seen and every sample up to seq N-1 answered). After a resume from a checkpoint it continues
// the checkpointed counts, and samples up to the checkpointed seq (the durable history of what
// was answered before the restart) are already answered: not accepted again, counted, not
// missed. A new epoch of the followed source ends the current stream: the caller asks
// starts_new_epoch() before accept(), ends the old stream (status, fresh filters) and calls
// start_epoch(); samples of an epoch already ended are ignored, counted.
// Only the stream's own writer counts (dds/stream_origin.hpp): samples of the followed stream
// from another participant, a new epoch started by another participant while the stream's
// writer lives, and seqs no real stream has are ignored and counted; a FINISHED counts only
// from the participant that publishes the stream's samples and only with a total not below
// what that stream already delivered. The writer arguments default to one fixed writer, for
// callers that have a single trusted one (the tests).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>

#include "grindid/checkpoint/checkpoint.hpp"
#include "grindid/dds/stream_origin.hpp"

namespace grindid::estimator {

class StreamTracker {
 public:
  // An empty source_id follows the first source a sample arrives from.
  explicit StreamTracker(std::string source_id);

  // Whether the sample begins an epoch of the followed source other than the current one (and
  // not one already ended): the current stream then ends. False before the first epoch.
  bool starts_new_epoch(const std::string& source_id, std::uint64_t epoch,
                        const dds::WriterId& writer = {},
                        const dds::StreamOrigins::StillMatched& matched = {}) const;
  // Whether the sample is of the followed source and of an epoch neither current nor ended: one
  // that starts_new_epoch() did not let start, since the stream's writer still lives. The caller
  // may hold it (held_epoch.hpp) until it does.
  bool awaits_start(const std::string& source_id, std::uint64_t epoch) const {
    return epoch_ && source_id == source_id_ && epoch != *epoch_ && !ended_epochs_.count(epoch);
  }
  // Ends the current epoch's stream and follows `epoch` from its first sample, counts from 0.
  void start_epoch(std::uint64_t epoch);
  // False for a sample of another source or of an ended epoch (ignored, counted, logged now and
  // then) and for one answered before a resume.
  bool accept(const std::string& source_id, std::uint64_t epoch, std::uint64_t seq,
              const dds::WriterId& writer = {},
              const dds::StreamOrigins::StillMatched& matched = {});
  // Continues the checkpointed stream: its source, first seq and counts; seqs up to last_seq
  // are already answered.
  void resume(const checkpoint::StreamPosition& position);
  // Where the stream stands, for a checkpoint; last_seq is the last seq accepted, and
  // last_utc_s is the caller's (the tracker does not see the samples' times).
  checkpoint::StreamPosition position() const;
  // Records a FINISHED status with the stream's total sample count.
  // from: the participant of the status writer.
  void on_finished(const std::string& source_id, std::uint64_t epoch,
                   std::uint64_t samples_published, const dds::ParticipantId& from = {});

  // The followed stream finished and its last sample (seq N-1) was accepted.
  bool complete() const;
  bool source_finished() const;

  const std::string& source_id() const { return source_id_; }
  std::uint64_t epoch() const { return epoch_.value_or(0); }
  std::uint64_t received() const { return received_; }
  std::uint64_t missed() const { return missed_; }
  std::uint64_t ignored() const { return ignored_; }
  // Samples and FINISHED statuses refused as forged or implausible (part of ignored()).
  std::uint64_t refused() const { return refused_; }
  std::uint64_t already_answered() const { return already_answered_; }
  std::optional<std::uint64_t> first_seq() const { return first_seq_; }
  std::optional<std::uint64_t> total() const;

 private:
  void ignore(const std::string& source_id, std::uint64_t epoch, const char* why);
  void refuse(const std::string& source_id, std::uint64_t epoch, const char* why);
  // Follows epoch of source_id_: sets epoch_ and the stream's key in origins_, built once per
  // epoch rather than per sample.
  void follow_epoch(std::uint64_t epoch);

  std::string source_id_;
  std::optional<std::uint64_t> epoch_;
  std::string stream_key_;  // "<source_id> epoch <epoch>", the key of the followed stream
  std::set<std::uint64_t> ended_epochs_;
  std::optional<std::uint64_t> first_seq_;
  std::uint64_t next_seq_ = 0;
  std::uint64_t received_ = 0;
  std::uint64_t missed_ = 0;
  std::uint64_t out_of_order_ = 0;
  std::uint64_t ignored_ = 0;
  std::optional<std::uint64_t> resumed_through_;  // last seq answered before the resume
  std::uint64_t already_answered_ = 0;
  std::uint64_t refused_ = 0;
  // FINISHED totals per (source, epoch) and the participant that sent them: only the stream
  // owner's counts, and a forged one can neither overwrite nor stand in for it.
  std::map<std::tuple<std::string, std::uint64_t, dds::ParticipantId>, std::uint64_t>
      finished_totals_;
  dds::StreamOrigins origins_;
};

}  // namespace grindid::estimator
