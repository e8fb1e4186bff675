// The whole comparison for one source of one run: segments, per-estimator metrics, pairwise
// differences and verdicts. Pure computation; tables and plots are made from this.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grindid/analysis/batch_fit.hpp"
#include "grindid/report/comparison.hpp"
#include "grindid/report/report_options.hpp"
#include "grindid/report/run_data.hpp"
#include "grindid/report/segment_metrics.hpp"
#include "grindid/report/segments.hpp"

namespace grindid::report {

struct SourceAnalysis {
  const SourceData* source = nullptr;
  std::vector<ContactSegment> segments;
  bool segments_from_estimates = false;  // no samples were recorded: contact from estimate flags
  std::vector<SegmentMetrics> metrics;   // segment-major, then estimator_id
  std::vector<PairwiseComparison> comparisons;  // per segment, every pair once
  std::vector<std::string> verdicts;            // one per segment
  // Per segment: the batch reference (batch_reference.hpp), with n free when some estimator
  // estimates it, else fixed at the fixed-n estimators' n; none without recorded samples.
  std::vector<std::optional<analysis::BatchFit>> batch;
  bool has_truth() const;
  bool any_estimates_exponent() const;
  // Metrics of one segment, in estimator order.
  std::vector<const SegmentMetrics*> metrics_of(int segment) const;
};

// source must outlive the result (the result points into it).
SourceAnalysis analyse_source(const SourceData& source, const AnalysisOptions& options);

}  // namespace grindid::report
