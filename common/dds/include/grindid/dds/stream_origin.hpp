// Which participant publishes each stream, so that nobody else can write into it.
//
// Without DDS-Security anyone on the domain can publish samples under any source id. Rows are
// stored once per key (INSERT OR IGNORE), so a forged sample that arrives first would win over
// the real one with the same seq, and a forged FINISHED would end the estimators mid-run. The
// rule: the participant whose writer first published a stream owns it; samples of the stream
// from any other participant are foreign (counted, skipped, never stored or estimated), and a
// FINISHED counts only from the owner's participant (its status writer shares the samples
// writer's GUID prefix). When the owner's writer is no longer matched (the source died: the
// lease unmatched it), the next writer takes the stream over: that is a source restarted under
// the same stream, not a forger racing a live one. This keeps a forger out of a running stream;
// it cannot stop one from starting a stream of its own under another epoch or id, which is what
// DDS-Security (deploy/security) is for.
// Plain C++ (the ids are the GUID bytes), not thread-safe: one owner thread uses it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

namespace grindid::dds {

using WriterId = std::array<std::uint8_t, 16>;       // a DataWriter's GUID
using ParticipantId = std::array<std::uint8_t, 12>;  // its participant's GUID prefix

ParticipantId participant_of(const WriterId& writer);
// "0f.a3.…" short hex of the participant prefix, for logs.
std::string to_string(const ParticipantId& participant);

// Seqs beyond this do not fit SQLite's signed INTEGER (a forged UINT64_MAX was stored as -1).
inline constexpr std::uint64_t kMaxSeq = 0x7fffffffffffffffULL;
// A seq this far past the stream's last one is no gap (a reader 60 s behind at 512 Hz misses
// 30 720): 2^32 samples are 97 days at 512 Hz.
inline constexpr std::uint64_t kMaxSeqJump = 1ULL << 32;
// Whether seq can follow last (nullopt: the stream's first) in a real stream: within kMaxSeq and
// no further than kMaxSeqJump ahead. Repeats and older seqs are plausible (the history resent).
bool plausible_seq(std::optional<std::uint64_t> last, std::uint64_t seq);

enum class Origin {
  kOwner,     // the stream's own writer (or the first one: it now owns the stream)
  kTakeover,  // a new writer took over from an owner that is no longer matched
  kForeign,   // another participant while the owner is alive: skip the sample
};

class StreamOrigins {
 public:
  // Whether a writer is still matched to the reader (from its subscription-matched events).
  using StillMatched = std::function<bool(const WriterId&)>;

  // Judges one sample of stream (e.g. "source_id" or "estimator_id/source_id", with its epoch)
  // from writer.
  Origin on_sample(const std::string& stream, const WriterId& writer,
                   const StillMatched& still_matched);
  // The participant that owns the stream; nullopt before its first sample.
  std::optional<ParticipantId> owner(const std::string& stream) const;
  // Whether the stream's owner writer is still matched (false without an owner).
  bool owner_alive(const std::string& stream, const StillMatched& still_matched) const;
  // True when the stream has no owner yet or participant is its owner.
  bool may_speak_for(const std::string& stream, const ParticipantId& participant) const;

  std::uint64_t foreign() const { return foreign_; }

 private:
  std::map<std::string, WriterId> owners_;
  std::uint64_t foreign_ = 0;
};

}  // namespace grindid::dds
