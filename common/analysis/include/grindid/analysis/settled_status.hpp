// Whether a segment's settled value may be read at all: the one rule, used by the summary and
// the report alike.
#pragma once

#include <cstddef>

namespace grindid::analysis {

enum class SettledStatus {
  kComplete,    // every sample of the settled window has an estimate, and some were updates
  kIncomplete,  // the estimates do not cover the settled window (the end of the segment)
  kNoUpdates,   // not one estimate of the segment was an update: nothing was estimated
};

// window_samples: samples in the segment's settled window (its last part, settled_window());
// window_estimates: how many of them the estimator answered; updates: estimates of the whole
// segment with the updated flag. A value averaged over part of the window, or over estimates
// that never fused a measurement, is not what the estimator settled to, so it gets none.
SettledStatus settled_status(std::size_t window_samples, std::size_t window_estimates,
                             std::size_t updates);

// "complete", "incomplete", "no updates".
const char* to_string(SettledStatus status);

}  // namespace grindid::analysis
