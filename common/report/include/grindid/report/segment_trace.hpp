// One estimator's estimates inside one contact segment, laid out per seq for the metrics and
// the paired comparisons between estimators.
#pragma once

#include <cstdint>
#include <vector>

#include "grindid/report/report_options.hpp"
#include "grindid/report/run_data.hpp"
#include "grindid/report/segments.hpp"

namespace grindid::report {

struct SegmentTrace {
  std::vector<const store::EstimateRow*> rows;  // the estimator's rows with seq in the segment
  std::vector<double> squared_force_error;  // (force_n - predicted_force_n)^2; NaN without sample
  // High-passed estimate: value minus its centred moving mean (window jitter_window_s).
  std::vector<double> stiffness_highpass, damping_highpass, exponent_highpass;
  // The settled window (grindid_analysis' settled_range over the segment's samples, with this
  // estimator's flags): rows[settled_begin, settled_end) lie in it, and it spans
  // settled_samples recorded samples (more than its rows where the estimator did not answer).
  std::size_t settled_begin = 0;
  std::size_t settled_end = 0;
  std::size_t settled_samples = 0;

  std::size_t size() const { return rows.size(); }
};

// samples must be ordered by seq (SourceData guarantees it).
SegmentTrace build_trace(const EstimatorSeries& series,
                         const std::vector<store::SampleRow>& samples,
                         const ContactSegment& segment, const AnalysisOptions& options);

// Centred moving mean of values with half-width `half` samples, shrinking at the edges.
std::vector<double> centred_moving_mean(const std::vector<double>& values, std::size_t half);

}  // namespace grindid::report
