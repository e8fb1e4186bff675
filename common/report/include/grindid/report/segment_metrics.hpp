// Per power level and estimator: the settled estimate and how the estimator got there.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "grindid/analysis/settled_status.hpp"
#include "grindid/report/segment_trace.hpp"
#include "grindid/report/statistics.hpp"

namespace grindid::report {

struct ParameterMetrics {
  MeanInterval settled;       // over the settled window, autocorrelation-aware interval
  double reported_sd = kNaN;  // the estimator's own sd, mean over the settled window
  // Time from engagement until the estimate stays inside settled.mean +- band; NaN if it never
  // does. The range recomputes it with the settled value at both interval ends.
  double settling_time_s = kNaN;
  double settling_time_min_s = kNaN;
  double settling_time_max_s = kNaN;
  double jitter = kNaN;  // RMS of the high-passed estimate in the settled window / |mean|
  double truth = kNaN;   // NaN when the run carries no truth
  bool truth_known() const { return std::isfinite(truth); }
  double relative_error() const { return (settled.mean - truth) / truth; }
};

struct SegmentMetrics {
  int segment = 0;
  std::string estimator_id;
  std::string algorithm;
  bool estimates_exponent = false;  // n is a state (ukf-n, rls-log) rather than fixed
  ParameterMetrics stiffness, damping, exponent;
  std::size_t estimates = 0;  // rows in the segment
  std::size_t settled_estimates = 0;
  // analysis::settled_status of the segment: unless kComplete the settled intervals (and what is
  // measured against them) are empty, and the tables say why.
  analysis::SettledStatus settled_status = analysis::SettledStatus::kComplete;
  bool has_settled_value() const { return settled_status == analysis::SettledStatus::kComplete; }
  std::size_t updates = 0, skipped = 0, rejected = 0, repaired = 0;  // from flags
  double force_rmse_n = kNaN;                                        // over the segment
  double settled_force_rmse_n = kNaN;                                // over the settled window
  double mean_nis = kNaN;  // over updated rows; ~1 for a well-tuned filter
  double update_mean_us = kNaN, update_p99_us = kNaN;

  // Slowest of h and b: the time the estimator as a whole needs (NaN if either never settles).
  double settling_time_s() const;
  double settling_time_min_s() const;
  double settling_time_max_s() const;
};

SegmentMetrics compute_metrics(const EstimatorSeries& series, const ContactSegment& segment,
                               const SegmentTrace& trace, const AnalysisOptions& options);

// Settling time of values (at times t, engagement at t0) to within band * |target| of target.
double settling_time(const std::vector<double>& t, const std::vector<double>& values, double t0,
                     double target, double band);

// Whether the algorithm estimates the exponent n.
bool algorithm_estimates_exponent(const std::string& algorithm);

}  // namespace grindid::report
