// Checkpoint files on disk: one per estimator id in a folder, replaced atomically (a temporary
// file in the same folder, fsync, rename, fsync of the folder), so a crash at any moment leaves
// either the previous checkpoint or the new one, never a mixture.
#pragma once

#include <optional>
#include <string>

#include "grindid/checkpoint/checkpoint.hpp"

namespace grindid::checkpoint {

// "<folder>/<estimator id, percent-encoded like the file's strings, '/' too>.checkpoint".
std::string checkpoint_path(const std::string& folder, const std::string& estimator_id);

// Creates the folder when missing. Throws CheckpointError naming the file and the system error.
void write_checkpoint_file(const std::string& path, const Checkpoint& checkpoint);

// std::nullopt when there is no such file. Throws CheckpointError naming the file for one that
// cannot be read or is malformed, truncated or damaged.
std::optional<Checkpoint> read_checkpoint_file(const std::string& path);

}  // namespace grindid::checkpoint
