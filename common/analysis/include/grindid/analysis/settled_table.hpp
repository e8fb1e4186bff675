// A text table in the spirit of the paper's Table 2: one row per contact segment (power level),
// one column per estimator, for damping, stiffness and exponent, with the truth when known.
#pragma once

#include <string>
#include <vector>

#include "grindid/analysis/settled.hpp"

namespace grindid::analysis {

struct EstimatorSegments {
  std::string estimator_id;
  std::vector<SegmentSummary> segments;  // from settled_by_segment / SettledTracker
};

struct SegmentTruth {
  double stiffness = 0.0;
  double damping = 0.0;
  double exponent = 0.0;
};

struct SettledTable {
  std::vector<EstimatorSegments> estimators;  // all segmented on the same in-contact flags
  std::vector<SegmentTruth> truth;            // per segment; empty when the data carry none
  double settled_fraction = kDefaultSettledFraction;  // for the caption
};

// Truth per segment from a SettledTracker fed with the true values as "estimates"
// (settled_fraction 1: the mean over the whole segment).
std::vector<SegmentTruth> truth_from_segments(const std::vector<SegmentSummary>& segments);

// Multi-line text; "mean ± sd" per cell, plus the relative error when the truth is known;
// "incomplete" or "no updates" for a segment without a settled value.
std::string format_settled_table(const SettledTable& table);

// Segments of the table without a settled value, one "estimator segment N: status" per entry.
std::vector<std::string> segments_without_settled_value(const SettledTable& table);

}  // namespace grindid::analysis
