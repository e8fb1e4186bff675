#include "grindid/report/segments.hpp"

#include <algorithm>
#include <cmath>

#include "grindid/estimation/estimator.hpp"
#include "grindid/report/statistics.hpp"

namespace grindid::report {
namespace {

void attach_truth(std::vector<ContactSegment>& segments,
                  const std::vector<store::TruthRow>& truth) {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    ContactSegment& segment = segments[i];
    const std::uint64_t middle = segment.seq_first + (segment.seq_last - segment.seq_first) / 2;
    const bool has_previous = i > 0;
    const std::uint64_t after = has_previous ? segments[i - 1].seq_last : 0;
    for (const auto& row : truth) {
      if (row.seq_begin > middle) break;
      if (has_previous && row.seq_begin <= after) continue;
      segment.truth = row;  // keep the latest one that qualifies
    }
  }
}

}  // namespace

std::vector<ContactSegment> find_contact_segments(const SourceData& source,
                                                  const AnalysisOptions& options) {
  std::vector<ContactSegment> segments;
  const auto& samples = source.samples;
  std::size_t i = 0;
  while (i < samples.size()) {
    if (!samples[i].in_contact) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < samples.size() && samples[j + 1].in_contact) ++j;
    ContactSegment segment;
    segment.seq_first = samples[i].seq;
    segment.seq_last = samples[j].seq;
    segment.t_begin = samples[i].stamp_s;
    segment.t_end = samples[j].stamp_s;
    segment.samples = j - i + 1;
    std::vector<double> power;
    for (std::size_t k = i; k <= j; ++k) power.push_back(samples[k].power_setpoint_w);
    segment.power_w = percentile(power, 50.0);
    if (segment.t_end - segment.t_begin >= options.min_segment_s) {
      segment.index = static_cast<int>(segments.size());
      segments.push_back(segment);
    }
    i = j + 1;
  }
  attach_truth(segments, source.truth);
  return segments;
}

std::vector<store::SampleRow> samples_from_estimates(const EstimatorSeries& series) {
  std::vector<store::SampleRow> samples;
  samples.reserve(series.rows.size());
  for (const auto& row : series.rows) {
    store::SampleRow sample;
    sample.source_id = row.source_id;
    sample.seq = row.seq;
    sample.stamp_s = row.stamp_s;
    sample.in_contact = (row.flags & estimation::kSkippedNoContact) == 0;
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace grindid::report
