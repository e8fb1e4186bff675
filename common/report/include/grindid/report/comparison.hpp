// Paired comparisons between two estimators on the same samples, and the one-line verdict.
// Pairing by seq removes what both estimators share (the same data, the same vibration), so a
// difference is judged against the variability of the difference itself, with the same
// autocorrelation-aware interval as the settled values (a Diebold-Mariano style test for the
// force prediction).
#pragma once

#include <string>
#include <vector>

#include "grindid/report/segment_metrics.hpp"
#include "grindid/report/segment_trace.hpp"

namespace grindid::report {

struct PairwiseComparison {
  int segment = 0;
  std::string first, second;                  // every difference is first - second
  MeanInterval stiffness, damping, exponent;  // settled window, paired by seq
  // Steadiness: (hp_h/h)^2 + (hp_b/b)^2 per seq in the settled window (hp = high-passed).
  MeanInterval steadiness;
  MeanInterval squared_force_error;  // over the whole segment, paired by seq
  double settling_time_s = kNaN;     // slowest-of-h-and-b settling time, first - second
  // Settling has one realisation per segment: called significant when the two settling-time
  // ranges (settled value at either interval end) do not overlap.
  bool settling_significant = false;
};

PairwiseComparison compare(const SegmentMetrics& first_metrics, const SegmentTrace& first_trace,
                           const SegmentMetrics& second_metrics, const SegmentTrace& second_trace,
                           double confidence);

// Per-seq steadiness score of one trace over its settled window (see PairwiseComparison).
std::vector<double> steadiness_scores(const SegmentTrace& trace, const SegmentMetrics& metrics);

// "steadier: ukf (jitter 0.010 % vs rls 0.31 %, significant); faster to settle: ...; better
// force prediction: ...". Compares the best estimator of each criterion with the runner-up.
std::string verdict(const std::vector<const SegmentMetrics*>& metrics,
                    const std::vector<PairwiseComparison>& comparisons);

// Combined relative jitter of h and b: sqrt(jitter_h^2 + jitter_b^2).
double combined_jitter(const SegmentMetrics& metrics);

}  // namespace grindid::report
