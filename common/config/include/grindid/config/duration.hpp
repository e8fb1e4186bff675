// Durations in configs: one reader and one conversion rule. A key's unit is its name's suffix,
// "_s" (seconds, fractions allowed) or "_ms" (whole milliseconds); both become
// std::chrono::milliseconds, seconds rounded to the nearest millisecond.
#pragma once

#include <chrono>
#include <string>

#include "grindid/config/mapping_reader.hpp"

namespace grindid::config {

enum class DurationBound { positive, non_negative };

// seconds rounded to the nearest millisecond (also for command-line values in seconds).
std::chrono::milliseconds milliseconds_from_seconds(double seconds);

// The key's duration, fallback when absent. ConfigError at the key for a value outside the bound,
// and (a programming error, caught by any test reading the key) a key without a unit suffix.
std::chrono::milliseconds optional_duration(const MappingReader& reader, const std::string& key,
                                            std::chrono::milliseconds fallback,
                                            DurationBound bound = DurationBound::positive);

}  // namespace grindid::config
