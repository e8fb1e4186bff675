#include "grindid/config/duration.hpp"

#include <cmath>
#include <stdexcept>

namespace grindid::config {
namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::chrono::milliseconds milliseconds_from_seconds(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(std::llround(seconds * 1000.0)));
}

std::chrono::milliseconds optional_duration(const MappingReader& reader, const std::string& key,
                                            std::chrono::milliseconds fallback,
                                            DurationBound bound) {
  std::chrono::milliseconds value;
  std::string unit;
  if (ends_with(key, "_ms")) {
    value = std::chrono::milliseconds(reader.optional<long long>(key, fallback.count()));
    unit = "milliseconds";
  } else if (ends_with(key, "_s")) {
    value = milliseconds_from_seconds(
        reader.optional<double>(key, static_cast<double>(fallback.count()) / 1000.0));
    unit = "seconds";
  } else {
    throw std::logic_error("duration key '" + key + "' names no unit (_s or _ms)");
  }
  if (bound == DurationBound::positive && value.count() <= 0)
    reader.fail(key, "must be > 0 (" + unit + ")");
  if (bound == DurationBound::non_negative && value.count() < 0)
    reader.fail(key, "must be >= 0 (" + unit + ")");
  return value;
}

}  // namespace grindid::config
