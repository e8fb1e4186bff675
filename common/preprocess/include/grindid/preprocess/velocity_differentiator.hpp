// Streaming velocity from sampled penetration, for files that carry no velocity column.
//
// Why this filter: the damping term b x^n x-dot is small, so any phase lag or gain error in
// x-dot at the vibration frequencies (wheel 53.75 Hz, robot mode ~22 Hz) biases b directly.
// A causal low-pass lags; a plain central difference loses 7 % of gain at 53.75 Hz (512 Hz).
// So both stages are symmetric, i.e. zero-phase, at the cost of a fixed delay:
//   1. 7-point central difference (6th order; gain error < 0.1 % up to fs/10), narrowed to 5, 3
//      points or a second-order one-sided difference at the ends of the data;
//   2. a symmetric windowed-sinc low-pass (Blackman) at cutoff_hz, flat (< 0.1 %) below about
//      0.75 * cutoff and with its transition band 0.75..1.25 * cutoff; it removes the f^2-rising
//      noise of the difference (1 um position noise at 512 Hz: 0.56 mm/s rms unfiltered, 0.21
//      mm/s at the default 100 Hz, which still passes the 53.75 Hz wheel tone unchanged).
//      Disabled when cutoff_hz >= 0.4 * sample rate.
// The sample rate is the mean spacing of the first samples: the data must be close to
// uniformly sampled. Delay = 3 + filter half-width samples (32 at 512 Hz, 100 Hz cutoff).
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

namespace grindid::preprocess {

class VelocityDifferentiator {
 public:
  // Throws std::invalid_argument unless cutoff_hz > 0.
  explicit VelocityDifferentiator(double cutoff_hz);

  // Appends a sample; times must increase.
  void push(double time_s, double position);
  // No more samples: the last ones get their velocity from shortened windows.
  void finish();
  // Velocity of the oldest sample not yet returned, once enough later samples are known.
  std::optional<double> pop();

  // Low-pass half-width in samples (known after the first samples were pushed).
  std::size_t filter_half_width() const { return half_width_; }

 private:
  static constexpr std::size_t kStencilHalf = 3;
  static constexpr std::size_t kRateProbe = 32;

  void design_filter();
  void compute_derivatives();
  double derivative_at(std::size_t i) const;
  void trim();

  double cutoff_hz_;
  bool finished_ = false;
  bool designed_ = false;
  std::size_t half_width_ = 0;
  std::vector<std::vector<double>> taps_;  // taps_[m]: symmetric kernel of half-width m

  // Global sample indices: pushed_ samples so far, derived_ raw derivatives, emitted_ outputs.
  std::size_t pushed_ = 0;
  std::size_t derived_ = 0;
  std::size_t emitted_ = 0;
  std::size_t sample_base_ = 0;  // global index of times_[0]
  std::size_t deriv_base_ = 0;   // global index of derivs_[0]
  std::deque<double> times_, positions_, derivs_;
};

}  // namespace grindid::preprocess
