// Contact segments: the power levels of a run, found from the samples' contact flags.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "grindid/report/report_options.hpp"
#include "grindid/report/run_data.hpp"

namespace grindid::report {

struct ContactSegment {
  int index = 0;  // 0-based in time order, after dropping blips
  std::uint64_t seq_first = 0;
  std::uint64_t seq_last = 0;
  double t_begin = 0.0;  // stamp of the first in-contact sample (engagement)
  double t_end = 0.0;
  double power_w = 0.0;  // median power set point over the segment
  std::size_t samples = 0;
  std::optional<store::TruthRow> truth;

  bool contains(std::uint64_t seq) const { return seq >= seq_first && seq <= seq_last; }
};

// Maximal runs of consecutive in-contact sample rows lasting at least min_segment_s. Each
// estimator's settled window in a segment is its own (build_trace in segment_trace.hpp: the
// rule of grindid_analysis' settled_by_segment, which ends it by the estimator's flags).
// Truth: the latest truth row with seq_begin after the previous segment and not past this
// segment's middle.
std::vector<ContactSegment> find_contact_segments(const SourceData& source,
                                                  const AnalysisOptions& options);

// Samples of a source without recorded samples, rebuilt from one estimator's flags
// (in contact = not skipped), so a run recorded without samples still has segments.
std::vector<store::SampleRow> samples_from_estimates(const EstimatorSeries& series);

}  // namespace grindid::report
