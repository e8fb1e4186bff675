#include "grindid/analysis/settled_status.hpp"

namespace grindid::analysis {

SettledStatus settled_status(std::size_t window_samples, std::size_t window_estimates,
                             std::size_t updates) {
  if (updates == 0) return SettledStatus::kNoUpdates;
  if (window_samples == 0 || window_estimates < window_samples) return SettledStatus::kIncomplete;
  return SettledStatus::kComplete;
}

const char* to_string(SettledStatus status) {
  switch (status) {
    case SettledStatus::kComplete:
      return "complete";
    case SettledStatus::kIncomplete:
      return "incomplete";
    case SettledStatus::kNoUpdates:
      return "no updates";
  }
  return "?";
}

}  // namespace grindid::analysis
