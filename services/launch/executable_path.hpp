// Where a launch file's executable names point to.
#pragma once

#include <string>

namespace grindid::launch {

// The folder of the running executable (/proc/self/exe), e.g. build/bin.
std::string own_bin_dir();

// Absolute names stay; other names are looked up in bin_dir first, then (plain names only) in
// PATH. Throws std::runtime_error naming the executable when nothing runnable is found.
std::string resolve_executable(const std::string& name, const std::string& bin_dir);

}  // namespace grindid::launch
