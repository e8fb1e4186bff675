#include "grindid/report/segment_trace.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "grindid/analysis/settled.hpp"
#include "grindid/report/statistics.hpp"

namespace grindid::report {
namespace {

const store::SampleRow* find_sample(const std::vector<store::SampleRow>& samples,
                                    std::uint64_t seq) {
  auto it = std::lower_bound(samples.begin(), samples.end(), seq,
                             [](const store::SampleRow& s, std::uint64_t v) { return s.seq < v; });
  return it != samples.end() && it->seq == seq ? &*it : nullptr;
}

// The seqs [first, last] of the estimator's settled window in the segment: the analysis rule
// over the segment's recorded samples, each suspect when the estimator answered it with other
// than a clean update. Sets trace.settled_samples.
std::pair<std::uint64_t, std::uint64_t> settled_seqs(const EstimatorSeries& series,
                                                     const std::vector<store::SampleRow>& samples,
                                                     const ContactSegment& segment,
                                                     const AnalysisOptions& options,
                                                     SegmentTrace& trace) {
  auto sample =
      std::lower_bound(samples.begin(), samples.end(), segment.seq_first,
                       [](const store::SampleRow& s, std::uint64_t v) { return s.seq < v; });
  auto row =
      std::lower_bound(series.rows.begin(), series.rows.end(), segment.seq_first,
                       [](const store::EstimateRow& r, std::uint64_t v) { return r.seq < v; });
  std::vector<const store::SampleRow*> points;
  std::vector<bool> suspect;
  for (; sample != samples.end() && sample->seq <= segment.seq_last; ++sample) {
    while (row != series.rows.end() && row->seq < sample->seq) ++row;
    const bool answered = row != series.rows.end() && row->seq == sample->seq;
    points.push_back(&*sample);
    suspect.push_back(answered && !analysis::clean_update(row->flags));
  }
  const analysis::SettledRange window = analysis::settled_range(
      points.size(), [&](std::size_t i) { return points[i]->stamp_s; },
      [&](std::size_t i) { return suspect[i]; }, options.settled_fraction);
  trace.settled_samples = window.size();
  if (window.size() == 0) return {segment.seq_last + 1, segment.seq_last};  // empty
  return {points[window.begin]->seq, points[window.end - 1]->seq};
}

std::vector<double> highpass(const std::vector<double>& values, std::size_t half) {
  const std::vector<double> trend = centred_moving_mean(values, half);
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = values[i] - trend[i];
  return out;
}

}  // namespace

std::vector<double> centred_moving_mean(const std::vector<double>& values, std::size_t half) {
  const std::size_t n = values.size();
  // Prefix sums over finite values (and their count) so NaN rows do not poison the mean.
  std::vector<double> sum(n + 1, 0.0);
  std::vector<std::size_t> count(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const bool ok = std::isfinite(values[i]);
    sum[i + 1] = sum[i] + (ok ? values[i] : 0.0);
    count[i + 1] = count[i] + (ok ? 1 : 0);
  }
  std::vector<double> out(n, kNaN);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= half ? i - half : 0;
    const std::size_t hi = std::min(n, i + half + 1);
    const std::size_t c = count[hi] - count[lo];
    if (c > 0) out[i] = (sum[hi] - sum[lo]) / static_cast<double>(c);
  }
  return out;
}

SegmentTrace build_trace(const EstimatorSeries& series,
                         const std::vector<store::SampleRow>& samples,
                         const ContactSegment& segment, const AnalysisOptions& options) {
  SegmentTrace trace;
  const auto [settled_first, settled_last] = settled_seqs(series, samples, segment, options, trace);
  auto first =
      std::lower_bound(series.rows.begin(), series.rows.end(), segment.seq_first,
                       [](const store::EstimateRow& r, std::uint64_t v) { return r.seq < v; });
  std::vector<double> h, b, n, t;
  for (auto it = first; it != series.rows.end() && it->seq <= segment.seq_last; ++it) {
    trace.rows.push_back(&*it);
    const store::SampleRow* sample = find_sample(samples, it->seq);
    const double error = sample ? sample->force_n - it->predicted_force_n : kNaN;
    trace.squared_force_error.push_back(error * error);
    h.push_back(it->stiffness);
    b.push_back(it->damping);
    n.push_back(it->exponent);
    t.push_back(it->stamp_s);
    if (it->seq < settled_first) trace.settled_begin = trace.rows.size();
    if (it->seq <= settled_last) trace.settled_end = trace.rows.size();
  }
  std::vector<double> dt;
  for (std::size_t i = 1; i < t.size(); ++i) dt.push_back(t[i] - t[i - 1]);
  const double step = percentile(dt, 50.0);
  const std::size_t half =
      step > 0.0
          ? std::max<std::size_t>(
                1, static_cast<std::size_t>(std::llround(0.5 * options.jitter_window_s / step)))
          : 1;
  trace.stiffness_highpass = highpass(h, half);
  trace.damping_highpass = highpass(b, half);
  trace.exponent_highpass = highpass(n, half);
  return trace;
}

}  // namespace grindid::report
