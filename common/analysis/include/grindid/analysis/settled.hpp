// Settled estimates: what an estimator converged to in each contact segment.
// A segment is a maximal run of consecutive in-contact points; its settled estimate is the mean
// (and sample standard deviation) of the estimates over the last `settled_fraction` of its
// points, the paper's way of reading a converged value off an estimate trace. A segment whose
// estimates do not cover its settled window, or that has no updated estimate, gets no settled
// value (NaN means, see settled_status.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include "grindid/analysis/settled_status.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::analysis {

// The default settled window: the last 20 % of each segment. A shorter tail would be closer to
// the estimators' best value (their memories are as long as a contact, so the last estimates
// hold the most information): on the simulator (50 seeds x 5 levels x n in {1, 1.5}, b's walk
// 1e-4) every estimator's settled b is within 2 batch-fit sd of the truth in 95.6-96.2 % of the
// segments with 5 % and 92.5-94.6 % with 20 % (the batch fit itself: 95.8-96.0 %). But on the
// raw rig recordings the end of a contact (the tool lifting off) then weighs in: rls-log's
// settled h missed its 1 % bar by up to 1.7 % with 10 %.
inline constexpr double kDefaultSettledFraction = 0.2;

// The settled window of a segment of `samples` points: its last ceil(fraction * samples)
// points, at least one (and at most all). The one definition of the rule, used by the report
// as well.
std::size_t settled_window(std::size_t samples, double settled_fraction);

struct SeriesPoint {
  double time_s = 0.0;
  double power_w = 0.0;
  bool in_contact = false;
  estimation::Estimate estimate;
  // False for a sample the estimator did not answer (estimate ignored): the point still counts
  // towards the segment and its settled window, so a missing tail is seen as incomplete.
  bool has_estimate = true;
};

struct SegmentSummary {
  int segment = 0;       // 0, 1, ... in order of appearance
  double power_w = 0.0;  // power at the segment's first point
  double t_begin = 0.0;  // first and last in-contact point of the segment
  double t_end = 0.0;
  std::size_t samples = 0;            // points in the segment
  std::size_t settled_samples = 0;    // points in the settled window (the tail)
  std::size_t settled_estimates = 0;  // of them, with an estimate (the ones averaged)
  std::size_t updates = 0;            // estimates of the segment with the updated flag
  SettledStatus status = SettledStatus::kComplete;  // the means are NaN unless kComplete
  bool complete() const { return status == SettledStatus::kComplete; }
  double stiffness_mean = 0.0, stiffness_sd = 0.0;
  double damping_mean = 0.0, damping_sd = 0.0;
  double exponent_mean = 0.0, exponent_sd = 0.0;
};

// Streaming form: feed points in time order, call finish() after the last one. Memory is one
// segment's worth of (h, b, n), so it works on files of any length.
class SettledTracker {
 public:
  // Throws std::invalid_argument unless 0 < settled_fraction <= 1.
  explicit SettledTracker(double settled_fraction = kDefaultSettledFraction);

  void add(const SeriesPoint& point);
  // Closes a segment still open at the end of the data.
  void finish();
  const std::vector<SegmentSummary>& segments() const { return segments_; }

 private:
  struct Values {
    double stiffness, damping, exponent;
    bool has_estimate;
  };
  void close_segment();

  double fraction_;
  bool open_ = false;
  SegmentSummary current_;
  std::vector<Values> values_;
  std::vector<SegmentSummary> segments_;
};

std::vector<SegmentSummary> settled_by_segment(const std::vector<SeriesPoint>& series,
                                               double settled_fraction = kDefaultSettledFraction);

}  // namespace grindid::analysis
