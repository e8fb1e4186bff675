// An estimator checkpoint: which estimator, which stream and how far it had answered it, and the
// estimator's complete state (grindid/estimation/estimator_state.hpp).
//
// The file is text, one item per line, so that it can be read and compared by eye:
//   grindid-estimator-checkpoint 2          the format and its version (2: with the epoch)
//   estimator_id ukf-1                      strings percent-encoded: bytes outside '!'..'~'
//   source_id sim-7                         and '%' itself are written %XX
//   epoch 1766250000123456                  the stream's epoch: (source_id, epoch) is the stream
//   first_seq 0                             the first sample of the stream it answered
//   last_seq 5119                           the last sample answered with this state
//   last_utc_s 1.a7b3c4d5e6f7p+30           that sample's utc_s (hexadecimal float, may be nan)
//   received 5120                           samples answered and missed so far (the status
//   missed 0                                counts, continued after a resume)
//   algorithm ukf
//   config_fingerprint 0123456789abcdef     16 hex digits
//   layout_version 1
//   entries 57                              then exactly that many "name value" lines, each
//   counters.updates 1.3ffp+11              value a C hexadecimal float without "0x" (bit exact;
//   ...                                     a NaN reads back as the quiet NaN)
//   ...
//   checksum 0123456789abcdef               FNV-1a 64 of every byte before this line
// and nothing after the checksum line. Anything else (another version, a missing or repeated
// line, a bad number, a checksum that does not match, more than the size limits) is refused
// with CheckpointError saying what and where; the parser never reads past its input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "grindid/estimation/estimator_state.hpp"

namespace grindid::checkpoint {

// Version 1 had no epoch: such a checkpoint is refused (the estimator starts fresh), since which
// start of its source it followed is unknown.
inline constexpr int kFormatVersion = 2;
// Limits that keep a hostile or damaged file from costing much: the largest estimator saves
// fewer than 100 entries.
inline constexpr std::size_t kMaxFileBytes = 1u << 20;
inline constexpr std::size_t kMaxEntries = 4096;
inline constexpr std::size_t kMaxStringBytes = 1024;

// How far the estimator had followed its stream.
struct StreamPosition {
  std::string source_id;
  std::uint64_t epoch = 0;  // (source_id, epoch) is the stream
  std::uint64_t first_seq = 0;
  std::uint64_t last_seq = 0;
  double last_utc_s = 0.0;
  std::uint64_t received = 0;
  std::uint64_t missed = 0;
};

struct Checkpoint {
  std::string estimator_id;
  StreamPosition stream;
  estimation::EstimatorState state;
};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string format_checkpoint(const Checkpoint& checkpoint);
// Throws CheckpointError ("line 7: ...").
Checkpoint parse_checkpoint(std::string_view text);

}  // namespace grindid::checkpoint
