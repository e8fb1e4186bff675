#include "grindid/report/segment_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "grindid/estimation/estimator.hpp"

namespace grindid::report {
namespace {

using Getter = double (*)(const store::EstimateRow&);

std::vector<double> column(const SegmentTrace& trace, Getter get) {
  std::vector<double> out;
  for (std::size_t i = 0; i < trace.size(); ++i) out.push_back(get(*trace.rows[i]));
  return out;
}

// The values of the trace's settled window.
std::vector<double> settled_part(const SegmentTrace& trace, const std::vector<double>& values) {
  return std::vector<double>(values.begin() + static_cast<std::ptrdiff_t>(trace.settled_begin),
                             values.begin() + static_cast<std::ptrdiff_t>(trace.settled_end));
}

double rms(const std::vector<double>& values) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    sum += values[i] * values[i];
    ++n;
  }
  return n == 0 ? kNaN : std::sqrt(sum / static_cast<double>(n));
}

ParameterMetrics parameter_metrics(const SegmentTrace& trace, const ContactSegment& segment,
                                   Getter value, Getter sd, const std::vector<double>& highpass,
                                   double truth, const AnalysisOptions& options) {
  ParameterMetrics m;
  m.settled = mean_interval(settled_part(trace, column(trace, value)), options.confidence);
  m.reported_sd = finite_mean(settled_part(trace, column(trace, sd)));
  m.truth = truth;
  const std::vector<double> t =
      column(trace, [](const store::EstimateRow& r) { return r.stamp_s; });
  const std::vector<double> v = column(trace, value);
  m.settling_time_s = settling_time(t, v, segment.t_begin, m.settled.mean, options.settling_band);
  m.settling_time_min_s = m.settling_time_max_s = m.settling_time_s;
  if (std::isfinite(m.settled.half_width)) {
    for (double target : {m.settled.lower(), m.settled.upper()}) {
      const double ts = settling_time(t, v, segment.t_begin, target, options.settling_band);
      // A never-settled variant makes the range open-ended.
      const double as_number = std::isfinite(ts) ? ts : INFINITY;
      m.settling_time_min_s = std::fmin(m.settling_time_min_s, as_number);
      m.settling_time_max_s = std::fmax(m.settling_time_max_s, as_number);
    }
  }
  m.jitter = rms(settled_part(trace, highpass)) / std::fabs(m.settled.mean);
  return m;
}

double slowest(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b))
    return std::isinf(a) || std::isinf(b) ? INFINITY : kNaN;
  return std::max(a, b);
}

}  // namespace

double SegmentMetrics::settling_time_s() const {
  return slowest(stiffness.settling_time_s, damping.settling_time_s);
}
double SegmentMetrics::settling_time_min_s() const {
  return slowest(stiffness.settling_time_min_s, damping.settling_time_min_s);
}
double SegmentMetrics::settling_time_max_s() const {
  return slowest(stiffness.settling_time_max_s, damping.settling_time_max_s);
}

bool algorithm_estimates_exponent(const std::string& algorithm) {
  return estimation::estimates_exponent(algorithm);
}

double settling_time(const std::vector<double>& t, const std::vector<double>& values, double t0,
                     double target, double band) {
  if (values.empty() || !std::isfinite(target)) return kNaN;
  const double tolerance = band * std::fabs(target);
  std::size_t first_inside = 0;  // index after the last excursion
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(std::fabs(values[i] - target) <= tolerance)) first_inside = i + 1;
  }
  if (first_inside >= values.size()) return kNaN;
  return std::max(0.0, t[first_inside] - t0);
}

SegmentMetrics compute_metrics(const EstimatorSeries& series, const ContactSegment& segment,
                               const SegmentTrace& trace, const AnalysisOptions& options) {
  SegmentMetrics m;
  m.segment = segment.index;
  m.estimator_id = series.estimator_id;
  m.algorithm = series.algorithm;
  m.estimates = trace.size();
  m.settled_estimates = trace.settled_end - trace.settled_begin;
  const auto& truth = segment.truth;
  m.stiffness = parameter_metrics(
      trace, segment, [](const store::EstimateRow& r) { return r.stiffness; },
      [](const store::EstimateRow& r) { return r.stiffness_sd; }, trace.stiffness_highpass,
      truth ? truth->stiffness : kNaN, options);
  m.damping = parameter_metrics(
      trace, segment, [](const store::EstimateRow& r) { return r.damping; },
      [](const store::EstimateRow& r) { return r.damping_sd; }, trace.damping_highpass,
      truth ? truth->damping : kNaN, options);
  m.exponent = parameter_metrics(
      trace, segment, [](const store::EstimateRow& r) { return r.exponent; },
      [](const store::EstimateRow& r) { return r.exponent_sd; }, trace.exponent_highpass,
      truth ? truth->exponent : kNaN, options);
  m.estimates_exponent = algorithm_estimates_exponent(series.algorithm);

  std::vector<double> nis, cost_us;
  for (const auto* row : trace.rows) {
    if (row->flags & estimation::kUpdated) {
      ++m.updates;
      nis.push_back(row->nis);
    }
    if (row->flags & estimation::kSkippedNoContact) ++m.skipped;
    if (row->flags & (estimation::kRejectedGate | estimation::kRejectedNonFinite)) ++m.rejected;
    if (row->flags & estimation::kCovarianceRepaired) ++m.repaired;
    cost_us.push_back(static_cast<double>(row->update_ns) * 1e-3);
  }
  m.mean_nis = finite_mean(nis);
  m.update_mean_us = finite_mean(cost_us);
  m.update_p99_us = percentile(cost_us, 99.0);
  m.force_rmse_n = std::sqrt(finite_mean(trace.squared_force_error));
  m.settled_force_rmse_n = std::sqrt(finite_mean(settled_part(trace, trace.squared_force_error)));
  m.settled_status =
      analysis::settled_status(trace.settled_samples, m.settled_estimates, m.updates);
  if (!m.has_settled_value()) {
    for (ParameterMetrics* p : {&m.stiffness, &m.damping, &m.exponent}) {
      const double truth = p->truth;
      *p = ParameterMetrics{};
      p->truth = truth;
    }
  }
  return m;
}

}  // namespace grindid::report
