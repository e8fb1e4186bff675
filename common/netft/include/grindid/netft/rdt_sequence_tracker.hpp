// Classifies RDT datagrams by rdt_sequence so that only new, in-order records become data.
// The sensor numbers its datagrams 1, 2, 3, ... (wrapping at 2^32); on a network that loses,
// duplicates and reorders datagrams each arrival is one of:
//   kNext       the expected one, or later (the skipped numbers are counted lost for now)
//   kDuplicate  a number already received
//   kLate       a number skipped earlier that arrives after a later one: counted as reordered,
//               and no longer lost, but not data (the output stays in order)
//   kTooOld     older than the window of kWindow numbers (cannot tell duplicate from late), or
//               older than the first arrival
// Every arrival is classified exactly once, so
//   arrivals = next + duplicates + late + too_old
//   highest - first + 1 = next + late + lost      (each number: data, late, or never seen)
#pragma once

#include <cstdint>

namespace grindid::netft {

enum class SequenceVerdict { kNext, kDuplicate, kLate, kTooOld };

struct SequenceCounts {
  std::uint64_t next = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t late = 0;
  std::uint64_t too_old = 0;
  std::uint64_t lost = 0;  // numbers skipped and not (yet) seen
};

class RdtSequenceTracker {
 public:
  static constexpr std::uint32_t kWindow = 64;

  SequenceVerdict classify(std::uint32_t rdt_sequence);
  // Numbers skipped by the last kNext arrival (0 when it was the expected one).
  std::uint32_t last_gap() const { return last_gap_; }
  const SequenceCounts& counts() const { return counts_; }
  bool started() const { return started_; }
  // Forget the baseline (a new stream started, e.g. after a restart request); counts stay.
  void reset();

 private:
  bool started_ = false;
  std::uint32_t first_ = 0;
  std::uint32_t highest_ = 0;
  // Bit i set: highest_ - i was received (bit 0 is highest_ itself).
  std::uint64_t seen_ = 0;
  std::uint32_t last_gap_ = 0;
  SequenceCounts counts_;
};

}  // namespace grindid::netft
