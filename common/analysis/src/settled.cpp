#include "grindid/analysis/settled.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace grindid::analysis {
namespace {

struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;
};

// Two-pass mean and sample standard deviation (0 for a single value).
template <class Get>
MeanSd mean_sd(const Get& get, std::size_t begin, std::size_t end) {
  MeanSd out;
  const double count = static_cast<double>(end - begin);
  for (std::size_t i = begin; i < end; ++i) out.mean += get(i);
  out.mean /= count;
  if (end - begin < 2) return out;
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) sum += (get(i) - out.mean) * (get(i) - out.mean);
  out.sd = std::sqrt(sum / (count - 1.0));
  return out;
}

}  // namespace

bool clean_update(std::uint32_t flags) {
  constexpr std::uint32_t kSuspect = estimation::kDownweighted | estimation::kReopened |
                                     estimation::kCovarianceRepaired | estimation::kNisHigh |
                                     estimation::kCorrelated;
  return (flags & estimation::kUpdated) != 0 && (flags & kSuspect) == 0;
}

std::size_t settled_window(std::size_t samples, double settled_fraction) {
  const auto tail = std::max<std::size_t>(
      1,
      static_cast<std::size_t>(std::ceil(settled_fraction * static_cast<double>(samples) - 1e-9)));
  return std::min(tail, samples);
}

SettledTracker::SettledTracker(double settled_fraction, double max_trim_s)
    : fraction_(settled_fraction), max_trim_s_(max_trim_s) {
  if (!(settled_fraction > 0.0 && settled_fraction <= 1.0)) {
    throw std::invalid_argument("settled_fraction: must be within (0, 1]");
  }
  if (!(max_trim_s >= 0.0)) throw std::invalid_argument("max_trim_s: must be >= 0");
}

void SettledTracker::add(const SeriesPoint& point) {
  if (!point.in_contact) {
    if (open_) close_segment();
    return;
  }
  if (!open_) {
    open_ = true;
    current_ = SegmentSummary{};
    current_.segment = static_cast<int>(segments_.size());
    current_.power_w = point.power_w;
    current_.t_begin = point.time_s;
    values_.clear();
  }
  current_.t_end = point.time_s;
  values_.push_back({point.time_s, point.estimate.stiffness, point.estimate.damping,
                     point.estimate.exponent, point.has_estimate,
                     point.has_estimate && !clean_update(point.estimate.flags)});
  if (point.has_estimate && (point.estimate.flags & estimation::kUpdated) != 0) ++current_.updates;
}

void SettledTracker::finish() {
  if (open_) close_segment();
}

void SettledTracker::close_segment() {
  open_ = false;
  const std::size_t n = values_.size();
  const SettledRange window = settled_range(
      n, [&](std::size_t i) { return values_[i].time_s; },
      [&](std::size_t i) { return values_[i].suspect; }, fraction_, max_trim_s_);
  current_.samples = n;
  current_.settled_samples = window.size();
  // The window's answered points, in order (all of them when the segment is complete).
  std::vector<Values> answered;
  for (std::size_t i = window.begin; i < window.end; ++i) {
    if (values_[i].has_estimate) answered.push_back(values_[i]);
  }
  current_.settled_estimates = answered.size();
  current_.status =
      settled_status(current_.settled_samples, current_.settled_estimates, current_.updates);
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  MeanSd h{kNone, kNone}, b{kNone, kNone}, e{kNone, kNone};
  if (current_.complete()) {
    const std::size_t m = answered.size();
    h = mean_sd([&](std::size_t i) { return answered[i].stiffness; }, 0, m);
    b = mean_sd([&](std::size_t i) { return answered[i].damping; }, 0, m);
    e = mean_sd([&](std::size_t i) { return answered[i].exponent; }, 0, m);
  }
  current_.stiffness_mean = h.mean;
  current_.stiffness_sd = h.sd;
  current_.damping_mean = b.mean;
  current_.damping_sd = b.sd;
  current_.exponent_mean = e.mean;
  current_.exponent_sd = e.sd;
  segments_.push_back(current_);
  values_.clear();
}

std::vector<SegmentSummary> settled_by_segment(const std::vector<SeriesPoint>& series,
                                               double settled_fraction, double max_trim_s) {
  SettledTracker tracker(settled_fraction, max_trim_s);
  for (const auto& point : series) tracker.add(point);
  tracker.finish();
  return tracker.segments();
}

}  // namespace grindid::analysis
