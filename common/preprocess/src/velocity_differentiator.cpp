#include "grindid/preprocess/velocity_differentiator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grindid::preprocess {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr std::size_t kMaxHalfWidth = 256;

double sinc(double x) {
  return x == 0.0 ? 1.0 : std::sin(kPi * x) / (kPi * x);
}

// Blackman-windowed sinc of half-width m, cutoff as a fraction of the sample rate, unit DC gain.
std::vector<double> lowpass_kernel(std::size_t m, double cutoff_fraction) {
  std::vector<double> kernel(2 * m + 1);
  double sum = 0.0;
  for (std::size_t j = 0; j < kernel.size(); ++j) {
    const double k = static_cast<double>(j) - static_cast<double>(m);
    const double phase = kPi * k / static_cast<double>(m + 1);
    const double window = 0.42 + 0.5 * std::cos(phase) + 0.08 * std::cos(2.0 * phase);
    kernel[j] = 2.0 * cutoff_fraction * sinc(2.0 * cutoff_fraction * k) * window;
    sum += kernel[j];
  }
  for (double& c : kernel) c /= sum;
  return kernel;
}

}  // namespace

VelocityDifferentiator::VelocityDifferentiator(double cutoff_hz) : cutoff_hz_(cutoff_hz) {
  if (!(cutoff_hz > 0.0) || !std::isfinite(cutoff_hz)) {
    throw std::invalid_argument("velocity_filter_cutoff_hz: must be a finite number > 0");
  }
}

void VelocityDifferentiator::push(double time_s, double position) {
  times_.push_back(time_s);
  positions_.push_back(position);
  ++pushed_;
}

void VelocityDifferentiator::finish() {
  finished_ = true;
}

std::size_t VelocityDifferentiator::filter_half_width_for(double cutoff_hz, double rate_hz) {
  if (!(cutoff_hz < 0.4 * rate_hz)) return 0;
  // Blackman: main-lobe transition ~ 5.5 * rate / length; make it half the cutoff wide.
  const double length = 5.5 * rate_hz / (0.5 * cutoff_hz);
  // Bounded before the conversion: at an absurd rate the length does not fit a size_t.
  return static_cast<std::size_t>(
      std::min(static_cast<double>(kMaxHalfWidth), std::ceil(length / 2.0)));
}

void VelocityDifferentiator::design_filter() {
  designed_ = true;
  half_width_ = 0;
  if (times_.size() >= 2) {
    const double dt = (times_.back() - times_.front()) / static_cast<double>(times_.size() - 1);
    const double rate_hz = 1.0 / dt;
    half_width_ = filter_half_width_for(cutoff_hz_, rate_hz);
    if (half_width_ > 0) {
      for (std::size_t m = 0; m <= half_width_; ++m) {
        taps_.push_back(lowpass_kernel(m, cutoff_hz_ / rate_hz));
      }
      return;
    }
  }
  taps_.push_back({1.0});
}

double VelocityDifferentiator::derivative_at(std::size_t i) const {
  const auto t = [&](std::size_t g) { return times_[g - sample_base_]; };
  const auto x = [&](std::size_t g) { return positions_[g - sample_base_]; };
  if (pushed_ < 2) return 0.0;
  const std::size_t after = pushed_ - 1 - i;
  const std::size_t k = std::min({kStencilHalf, i, after});
  if (k == 0) {  // first or last sample: one-sided difference, second order when possible
    if (pushed_ == 2) return (x(1) - x(0)) / (t(1) - t(0));
    if (i == 0) {
      const double h = (t(2) - t(0)) / 2.0;
      return (-3.0 * x(0) + 4.0 * x(1) - x(2)) / (2.0 * h);
    }
    const double h = (t(i) - t(i - 2)) / 2.0;
    return (3.0 * x(i) - 4.0 * x(i - 1) + x(i - 2)) / (2.0 * h);
  }
  const double h = (t(i + k) - t(i - k)) / (2.0 * static_cast<double>(k));
  const auto diff = [&](std::size_t j) { return x(i + j) - x(i - j); };
  switch (k) {
    case 1:
      return diff(1) / (2.0 * h);
    case 2:
      return (8.0 * diff(1) - diff(2)) / (12.0 * h);
    default:
      return (45.0 * diff(1) - 9.0 * diff(2) + diff(3)) / (60.0 * h);
  }
}

void VelocityDifferentiator::compute_derivatives() {
  while (derived_ < pushed_ && (finished_ || derived_ + kStencilHalf < pushed_)) {
    derivs_.push_back(derivative_at(derived_));
    ++derived_;
  }
}

std::optional<double> VelocityDifferentiator::pop() {
  if (emitted_ >= pushed_) return std::nullopt;
  if (!designed_) {
    if (!finished_ && pushed_ < kRateProbe) return std::nullopt;
    design_filter();
  }
  compute_derivatives();
  const std::size_t i = emitted_;
  if (!finished_ && i + half_width_ >= derived_) return std::nullopt;
  if (i >= derived_) return std::nullopt;
  const std::size_t after = derived_ - 1 - i;
  const std::size_t m = std::min({half_width_, i, after});
  const std::vector<double>& kernel = taps_[std::min(m, taps_.size() - 1)];
  const std::size_t used = (kernel.size() - 1) / 2;
  double v = 0.0;
  for (std::size_t j = 0; j < kernel.size(); ++j)
    v += kernel[j] * derivs_[i - used + j - deriv_base_];
  ++emitted_;
  trim();
  return v;
}

void VelocityDifferentiator::trim() {
  // Keep the samples the next derivatives need and the derivatives the next outputs need.
  const std::size_t keep_samples = derived_ > kStencilHalf ? derived_ - kStencilHalf : 0;
  while (sample_base_ < keep_samples && !times_.empty()) {
    times_.pop_front();
    positions_.pop_front();
    ++sample_base_;
  }
  const std::size_t keep_derivs = emitted_ > half_width_ ? emitted_ - half_width_ : 0;
  while (deriv_base_ < keep_derivs && !derivs_.empty()) {
    derivs_.pop_front();
    ++deriv_base_;
  }
}

}  // namespace grindid::preprocess
