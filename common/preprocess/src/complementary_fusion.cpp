#include "grindid/preprocess/complementary_fusion.hpp"

#include <cmath>
#include <stdexcept>

namespace grindid::preprocess {
namespace {

constexpr std::size_t kCorrectionHalfWidth = 24;
constexpr double kCorrectionBand = 0.4;  // of the sample rate

// w in rad/sample.
double double_integral_correction(double w) {
  const double s = std::sin(0.5 * w) / (0.5 * w);
  return s * s;
}
// D2(w) / (j w) = j * 4 sin^2(w/2) / w: the imaginary part.
double single_integral_correction(double w) {
  const double s = std::sin(0.5 * w);
  return 4.0 * s * s / w;
}

// Q with A = [1 -2 1] * Q, for a symmetric zero-sum A: two running sums.
Kernel divide_by_second_difference(const Kernel& a) {
  Kernel q(a.size() - 2, 0.0);
  double previous = 0.0;
  double before = 0.0;
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = a[j] + 2.0 * previous - before;
    before = previous;
    previous = q[j];
  }
  return q;
}

}  // namespace

ComplementaryFusion design_complementary_fusion(double rate_hz, double crossover_hz) {
  if (!(rate_hz > 0.0) || !(crossover_hz > 0.0) || !(crossover_hz < 0.1 * rate_hz)) {
    throw std::invalid_argument("crossover_hz: must be > 0 and below a tenth of the rate (" +
                                std::to_string(rate_hz) + " Hz)");
  }
  const double fraction = crossover_hz / rate_hz;
  const Kernel k = blackman_lowpass(blackman_half_width(fraction), fraction);
  const Kernel a = subtract(identity_kernel(0), k);
  const Kernel q = divide_by_second_difference(a);
  const Kernel aq = convolve(a, q);

  ComplementaryFusion f;
  f.high_identity = convolve(a, a);
  f.low = subtract(identity_kernel(0), f.high_identity);
  const double dt = 1.0 / rate_hz;
  f.low_rate = convolve(f.low, central_difference7());
  for (double& c : f.low_rate) c /= dt;
  f.high = convolve(aq, least_squares_kernel(kCorrectionHalfWidth, kCorrectionBand, true,
                                             &double_integral_correction));
  for (double& c : f.high) c *= dt * dt;
  f.high_rate = convolve(aq, least_squares_kernel(kCorrectionHalfWidth, kCorrectionBand, false,
                                                  &single_integral_correction));
  for (double& c : f.high_rate) c *= dt;
  f.half_width = half_width_of(f.high);
  for (const Kernel* kernel : {&f.low, &f.low_rate, &f.high_rate}) {
    f.half_width = std::max(f.half_width, half_width_of(*kernel));
  }
  return f;
}

}  // namespace grindid::preprocess
