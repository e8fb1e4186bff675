#include "grindid/report/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace grindid::report {
namespace {

// Rows [begin, end) of a trace.
struct RowRange {
  std::size_t begin = 0;
  std::size_t end = 0;
};

RowRange all_rows(const SegmentTrace& trace) {
  return {0, trace.size()};
}

RowRange settled_rows(const SegmentTrace& trace) {
  return {trace.settled_begin, trace.settled_end};
}

// value_a(i) - value_b(j) for the rows i of a and j of b within their ranges with equal seq.
template <class ValueA, class ValueB>
std::vector<double> paired_differences(const SegmentTrace& a, RowRange range_a,
                                       const SegmentTrace& b, RowRange range_b, ValueA value_a,
                                       ValueB value_b) {
  std::vector<double> out;
  std::size_t i = range_a.begin;
  std::size_t j = range_b.begin;
  while (i < range_a.end && j < range_b.end) {
    const auto seq_a = a.rows[i]->seq;
    const auto seq_b = b.rows[j]->seq;
    if (seq_a < seq_b) {
      ++i;
    } else if (seq_b < seq_a) {
      ++j;
    } else {
      out.push_back(value_a(i) - value_b(j));
      ++i;
      ++j;
    }
  }
  return out;
}

std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g %%", fraction * 100.0);
  return buffer;
}

std::string seconds(double s) {
  if (std::isinf(s)) return "never";
  if (!std::isfinite(s)) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g s", s);
  return buffer;
}

std::string newton(double n) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g N", n);
  return buffer;
}

const PairwiseComparison* find_pair(const std::vector<PairwiseComparison>& comparisons,
                                    const std::string& a, const std::string& b, bool& swapped) {
  for (const auto& c : comparisons) {
    if (c.first == a && c.second == b) {
      swapped = false;
      return &c;
    }
    if (c.first == b && c.second == a) {
      swapped = true;
      return &c;
    }
  }
  return nullptr;
}

// Orders by a score (lower is better; NaN last) and returns best and runner-up.
template <class Score>
std::pair<const SegmentMetrics*, const SegmentMetrics*> best_two(
    const std::vector<const SegmentMetrics*>& metrics, Score score) {
  std::vector<const SegmentMetrics*> sorted = metrics;
  auto key = [&](const SegmentMetrics* m) {
    const double s = score(*m);
    return std::isnan(s) ? INFINITY : s;
  };
  std::stable_sort(sorted.begin(), sorted.end(),
                   [&](const auto* x, const auto* y) { return key(x) < key(y); });
  return {sorted[0], sorted[1]};
}

std::string significance(bool significant) {
  return significant ? "significant" : "not significant";
}

}  // namespace

double combined_jitter(const SegmentMetrics& m) {
  return std::hypot(m.stiffness.jitter, m.damping.jitter);
}

std::vector<double> steadiness_scores(const SegmentTrace& trace, const SegmentMetrics& metrics) {
  std::vector<double> out;
  const double h = metrics.stiffness.settled.mean;
  const double b = metrics.damping.settled.mean;
  for (std::size_t i = trace.settled_begin; i < trace.settled_end; ++i) {
    const double rh = trace.stiffness_highpass[i] / h;
    const double rb = trace.damping_highpass[i] / b;
    out.push_back(rh * rh + rb * rb);
  }
  return out;
}

PairwiseComparison compare(const SegmentMetrics& ma, const SegmentTrace& a,
                           const SegmentMetrics& mb, const SegmentTrace& b, double confidence) {
  PairwiseComparison c;
  c.segment = ma.segment;
  c.first = ma.estimator_id;
  c.second = mb.estimator_id;
  auto settled = [&](auto get) {
    return mean_interval(
        paired_differences(
            a, settled_rows(a), b, settled_rows(b), [&](std::size_t i) { return get(*a.rows[i]); },
            [&](std::size_t j) { return get(*b.rows[j]); }),
        confidence);
  };
  // Settled windows are compared only when both estimators have a settled value.
  if (ma.has_settled_value() && mb.has_settled_value()) {
    c.stiffness = settled([](const store::EstimateRow& r) { return r.stiffness; });
    c.damping = settled([](const store::EstimateRow& r) { return r.damping; });
    c.exponent = settled([](const store::EstimateRow& r) { return r.exponent; });
    const std::vector<double> sa = steadiness_scores(a, ma);
    const std::vector<double> sb = steadiness_scores(b, mb);
    c.steadiness = mean_interval(paired_differences(
                                     a, settled_rows(a), b, settled_rows(b),
                                     [&](std::size_t i) { return sa[i - a.settled_begin]; },
                                     [&](std::size_t j) { return sb[j - b.settled_begin]; }),
                                 confidence);
  }
  c.squared_force_error = mean_interval(
      paired_differences(
          a, all_rows(a), b, all_rows(b), [&](std::size_t i) { return a.squared_force_error[i]; },
          [&](std::size_t j) { return b.squared_force_error[j]; }),
      confidence);
  c.settling_time_s = ma.settling_time_s() - mb.settling_time_s();
  c.settling_significant = ma.settling_time_max_s() < mb.settling_time_min_s() ||
                           mb.settling_time_max_s() < ma.settling_time_min_s();
  return c;
}

std::string verdict(const std::vector<const SegmentMetrics*>& metrics,
                    const std::vector<PairwiseComparison>& comparisons) {
  if (metrics.empty()) return "no estimates in this segment";
  if (metrics.size() == 1) return "only one estimator (" + metrics[0]->estimator_id + ")";
  std::string out;
  bool swapped = false;

  auto [steady, steady_next] =
      best_two(metrics, [](const SegmentMetrics& m) { return combined_jitter(m); });
  const auto* pair =
      find_pair(comparisons, steady->estimator_id, steady_next->estimator_id, swapped);
  out += "steadier: " + steady->estimator_id + " (jitter " + percent(combined_jitter(*steady)) +
         " vs " + steady_next->estimator_id + " " + percent(combined_jitter(*steady_next)) + ", " +
         significance(pair && pair->steadiness.excludes_zero()) + ")";

  auto [fast, fast_next] =
      best_two(metrics, [](const SegmentMetrics& m) { return m.settling_time_s(); });
  pair = find_pair(comparisons, fast->estimator_id, fast_next->estimator_id, swapped);
  out += "; faster to settle: " + fast->estimator_id + " (" + seconds(fast->settling_time_s()) +
         " vs " + fast_next->estimator_id + " " + seconds(fast_next->settling_time_s()) + ", " +
         significance(pair && pair->settling_significant) + ")";

  auto [force, force_next] =
      best_two(metrics, [](const SegmentMetrics& m) { return m.force_rmse_n; });
  pair = find_pair(comparisons, force->estimator_id, force_next->estimator_id, swapped);
  out += "; better force prediction: " + force->estimator_id + " (RMSE " +
         newton(force->force_rmse_n) + " vs " + force_next->estimator_id + " " +
         newton(force_next->force_rmse_n) + ", " +
         significance(pair && pair->squared_force_error.excludes_zero()) + ")";
  return out;
}

}  // namespace grindid::report
