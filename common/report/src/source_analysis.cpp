#include "grindid/report/source_analysis.hpp"

#include <cmath>

#include "grindid/report/batch_reference.hpp"
#include "grindid/report/segment_trace.hpp"

namespace grindid::report {

bool SourceAnalysis::has_truth() const {
  for (const auto& s : segments) {
    if (s.truth) return true;
  }
  return false;
}

bool SourceAnalysis::any_estimates_exponent() const {
  for (const auto& m : metrics) {
    if (m.estimates_exponent) return true;
  }
  return false;
}

std::vector<const SegmentMetrics*> SourceAnalysis::metrics_of(int segment) const {
  std::vector<const SegmentMetrics*> out;
  for (const auto& m : metrics) {
    if (m.segment == segment) out.push_back(&m);
  }
  return out;
}

SourceAnalysis analyse_source(const SourceData& source, const AnalysisOptions& options) {
  SourceAnalysis result;
  result.source = &source;
  const std::vector<store::SampleRow>* samples = &source.samples;
  std::vector<store::SampleRow> rebuilt;
  if (source.samples.empty() && !source.estimators.empty()) {
    rebuilt = samples_from_estimates(source.estimators.front());
    samples = &rebuilt;
    result.segments_from_estimates = true;
  }
  SourceData view;  // segments need the samples and the truth only
  view.samples = *samples;
  view.truth = source.truth;
  result.segments = find_contact_segments(view, options);

  for (const auto& segment : result.segments) {
    std::vector<SegmentTrace> traces;
    const std::size_t first_metric = result.metrics.size();
    const std::size_t first_comparison = result.comparisons.size();
    for (const auto& series : source.estimators) {
      traces.push_back(build_trace(series, source.samples, segment, options));
      result.metrics.push_back(compute_metrics(series, segment, traces.back(), options));
    }
    for (std::size_t a = 0; a < traces.size(); ++a) {
      for (std::size_t b = a + 1; b < traces.size(); ++b) {
        result.comparisons.push_back(compare(result.metrics[first_metric + a], traces[a],
                                             result.metrics[first_metric + b], traces[b],
                                             options.confidence));
      }
    }
    const std::vector<PairwiseComparison> of_segment(
        result.comparisons.begin() + static_cast<std::ptrdiff_t>(first_comparison),
        result.comparisons.end());
    // Only estimators with a settled value take part in the verdict; the others are named.
    std::vector<const SegmentMetrics*> settled;
    std::string unsettled;
    for (const auto* m : result.metrics_of(segment.index)) {
      if (m->has_settled_value()) {
        settled.push_back(m);
      } else {
        unsettled += (unsettled.empty() ? "" : ", ") + m->estimator_id + " " +
                     analysis::to_string(m->settled_status);
      }
    }
    std::string text = verdict(settled, of_segment);
    if (!unsettled.empty()) text += "; no settled value: " + unsettled;
    result.verdicts.push_back(text);
  }
  const bool free_exponent = result.any_estimates_exponent();
  for (const auto& segment : result.segments) {
    double fixed_exponent = 1.0;
    for (const SegmentMetrics* m : result.metrics_of(segment.index)) {
      if (!m->estimates_exponent && std::isfinite(m->exponent.settled.mean)) {
        fixed_exponent = m->exponent.settled.mean;
        break;
      }
    }
    result.batch.push_back(batch_reference(source.samples, segment, free_exponent, fixed_exponent));
  }
  return result;
}

}  // namespace grindid::report
