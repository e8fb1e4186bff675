#include "grindid/app/rate_limited_log.hpp"

namespace grindid::app {

RateLimitedLog::RateLimitedLog(std::chrono::milliseconds period, int burst)
    : period_(period), burst_(burst < 1 ? 1 : burst) {}

bool RateLimitedLog::log(spdlog::level::level_enum level, const std::string& kind,
                         const std::string& message, Clock::time_point now) {
  auto [it, inserted] = kinds_.try_emplace(kind);
  Kind& k = it->second;
  if (inserted || now - k.period_start >= period_) {
    k.period_start = now;
    k.logged_in_period = 0;
  }
  if (k.logged_in_period >= burst_) {
    ++k.suppressed;
    return false;
  }
  ++k.logged_in_period;
  if (k.suppressed > 0) {
    spdlog::log(level, "{} ({} more {} message(s) suppressed)", message, k.suppressed, kind);
    k.suppressed = 0;
  } else {
    spdlog::log(level, "{}", message);
  }
  return true;
}

std::uint64_t RateLimitedLog::suppressed(const std::string& kind) const {
  const auto it = kinds_.find(kind);
  return it == kinds_.end() ? 0 : it->second.suppressed;
}

}  // namespace grindid::app
