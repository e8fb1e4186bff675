// Turns a library's std::invalid_argument into a ConfigError at the YAML key it is about.
#pragma once

#include <string>
#include <vector>

#include "grindid/config/mapping_reader.hpp"

namespace grindid::config::detail {

// The key of `keys` that the message names first (whole-word match), or "" if none.
std::string first_named_key(const std::string& message, const std::vector<std::string>& keys);

// ConfigError at the named key of entry (at the entry when no key is named).
[[noreturn]] void fail_at_named_key(const MappingReader& entry, const std::string& message,
                                    const std::vector<std::string>& keys);

}  // namespace grindid::config::detail
