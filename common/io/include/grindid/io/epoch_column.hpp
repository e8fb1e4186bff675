// The stream epoch a recording carries. A grindid export of a stream's samples, e.g.
//   sqlite3 -header -csv run.db "SELECT * FROM samples WHERE source_id = 'sim-7' AND epoch = E"
// has the samples table's `epoch` column; replaying it under that epoch makes it the same stream
// as the one recorded (README "Streams and epochs"), instead of a new one named by the file's hash.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace grindid::io {

inline constexpr const char* kEpochColumn = "epoch";

// The epoch of the `epoch` column of the contact CSV at path; std::nullopt when its header has no
// such column or no row carries one. The header and the lines skipped are those of
// ContactLineDecoder; a row too short to reach the column is left to the decoder's malformed-row
// policy. Throws CsvError ("FILE:LINE: reason") when a row's epoch is not an integer in
// 1..2^63-1 (0 is the epoch of rows recorded before epochs, no stream's own) or differs from the
// first row's (a recording replays as one stream), std::runtime_error when the file cannot be read.
std::optional<std::uint64_t> read_epoch_column(const std::string& path);

}  // namespace grindid::io
