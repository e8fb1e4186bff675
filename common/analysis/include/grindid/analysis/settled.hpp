// Settled estimates: what an estimator converged to in each contact segment.
// A segment is a maximal run of consecutive in-contact points; its settled estimate is the mean
// (and sample standard deviation) of the estimates over its settled window (settled_range
// below: a short tail, ending before the lift-off), the paper's way of reading a
// converged value off an estimate trace. A segment whose
// estimates do not cover its settled window, or that has no updated estimate, gets no settled
// value (NaN means, see settled_status.hpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grindid/analysis/settled_status.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::analysis {

// The settled window of a segment: its last `settled_fraction` of points, ending at the
// estimator's last clean update of the segment (clean_update below) when the segment ends in a
// run of answered estimates that are not, cutting at most `max_trim_s` before the segment's
// last point. (A point the estimator did not answer ends the trim: a missing tail stays
// visible as an incomplete window, settled_status.hpp.) The one definition of the rule, used
// by the offline table, the summary and the report alike.
//
// Why a short window: the estimators' memories are as long as a contact, so the last estimates
// hold the most information; a mean over the last 20 % also averages in the estimates of 80 %
// of the data. On the simulator (200 seeds x 5 levels x n in {1, 1.5}, 2000 segments,
// information_limit_test.cpp) the estimators' settled b was within 2 batch-fit sd of the truth
// in 92.5-93.8 % of the segments with the last 20 %, in 94.7-94.8 % with this rule (5 %),
// and 94.8-95.0 % with the final estimate alone; the batch fit itself: 95.0 %.
// Why the trim: on a raw rig recording the contact ends with the tool lifting off, where the
// fused motion is least accurate: the estimators leave the model there, their last ~0.5-0.7 s
// of estimates carry the NIS and whiteness alarms (or are rejected or down-weighted) and move h
// by up to 5 %, and a 5-10 % window reaching the end put rls-log's settled h up to 1.7 % off.
// A fixed margin before the end would cost the simulator's clean lift-off ramps, which hold
// much of b's information (x-dot is largest there): with 0.5-0.75 s cut, b was within 2 batch
// sd in only 93.3-94.0 %. The estimators' own flags say where their model stopped holding, per
// estimator, at any sample rate. The trim is bounded (an alarm that stays raised, e.g. on
// coloured noise, must not push the window back into the contact's start) and never passes the
// segment's middle.
inline constexpr double kDefaultSettledFraction = 0.05;
inline constexpr double kSettledMaxTrimS = 1.0;

// An estimate the estimator fused cleanly: updated, with neither an outlier weight, a reopen,
// a covariance repair nor a raised NIS or whiteness alarm.
bool clean_update(std::uint32_t flags);

// The settled window of a segment as the half-open range [begin, end) of its points.
struct SettledRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
};

// The window of a segment of `samples` points at times time_s(0..samples-1) (increasing),
// suspect(i) telling whether point i holds an answered estimate that is not a clean update:
// `end` drops the segment's trailing run of suspect points, but no point more than
// min(max_trim_s, half the segment's duration) before the last one (and keeps at least one);
// the window is the last max(1, ceil(settled_fraction * samples)) points before `end`, or all.
template <class TimeOf, class SuspectOf>
SettledRange settled_range(std::size_t samples, const TimeOf& time_s, const SuspectOf& suspect,
                           double settled_fraction, double max_trim_s = kSettledMaxTrimS);

// ceil(fraction * samples), at least one point and at most all: the window's length (fewer
// points where the trimmed segment has fewer).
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
  // Throws std::invalid_argument unless 0 < settled_fraction <= 1 and max_trim_s >= 0.
  explicit SettledTracker(double settled_fraction = kDefaultSettledFraction,
                          double max_trim_s = kSettledMaxTrimS);

  void add(const SeriesPoint& point);
  // Closes a segment still open at the end of the data.
  void finish();
  const std::vector<SegmentSummary>& segments() const { return segments_; }

 private:
  struct Values {
    double time_s, stiffness, damping, exponent;
    bool has_estimate, suspect;
  };
  void close_segment();

  double fraction_;
  double max_trim_s_;
  bool open_ = false;
  SegmentSummary current_;
  std::vector<Values> values_;
  std::vector<SegmentSummary> segments_;
};

std::vector<SegmentSummary> settled_by_segment(const std::vector<SeriesPoint>& series,
                                               double settled_fraction = kDefaultSettledFraction,
                                               double max_trim_s = kSettledMaxTrimS);

template <class TimeOf, class SuspectOf>
SettledRange settled_range(std::size_t samples, const TimeOf& time_s, const SuspectOf& suspect,
                           double settled_fraction, double max_trim_s) {
  if (samples == 0) return {};
  const double first = time_s(std::size_t{0});
  const double last = time_s(samples - 1);
  const double earliest_end = last - std::min(max_trim_s, 0.5 * (last - first));
  std::size_t end = samples;
  while (end > 1 && suspect(end - 1) && time_s(end - 2) >= earliest_end) --end;
  const std::size_t window = std::min(settled_window(samples, settled_fraction), end);
  return {end - window, end};
}

}  // namespace grindid::analysis
