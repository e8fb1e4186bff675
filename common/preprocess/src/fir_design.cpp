#include "grindid/preprocess/fir_design.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grindid::preprocess {
namespace {

constexpr double kPi = 3.141592653589793;

double sinc(double x) {
  return x == 0.0 ? 1.0 : std::sin(kPi * x) / (kPi * x);
}

double blackman(double k, std::size_t m) {
  const double phase = kPi * k / static_cast<double>(m + 1);
  return 0.42 + 0.5 * std::cos(phase) + 0.08 * std::cos(2.0 * phase);
}

}  // namespace

Kernel blackman_lowpass(std::size_t m, double cutoff_fraction) {
  Kernel kernel(2 * m + 1);
  double sum = 0.0;
  for (std::size_t j = 0; j < kernel.size(); ++j) {
    const double k = static_cast<double>(j) - static_cast<double>(m);
    kernel[j] = 2.0 * cutoff_fraction * sinc(2.0 * cutoff_fraction * k) * blackman(k, m);
    sum += kernel[j];
  }
  for (double& c : kernel) c /= sum;
  return kernel;
}

std::size_t blackman_half_width(double transition_fraction) {
  // Blackman main lobe: the transition is about 5.5 / length wide.
  return static_cast<std::size_t>(std::ceil(5.5 / transition_fraction / 2.0));
}

Kernel fractional_advance(double advance, std::size_t m) {
  if (advance == 0.0) return identity_kernel(m);
  if (std::abs(advance) > static_cast<double>(m)) {
    throw std::invalid_argument("fractional_advance: advance beyond the kernel");
  }
  Kernel kernel(2 * m + 1);
  double sum = 0.0;
  for (std::size_t j = 0; j < kernel.size(); ++j) {
    const double k = static_cast<double>(j) - static_cast<double>(m);
    // The window is centred on the advanced point so the kernel stays a shifted, windowed sinc.
    const double u = k - advance;
    const double window = std::abs(u) >= static_cast<double>(m + 1) ? 0.0 : blackman(u, m);
    kernel[j] = sinc(u) * window;
    sum += kernel[j];
  }
  for (double& c : kernel) c /= sum;
  return kernel;
}

Kernel identity_kernel(std::size_t m) {
  Kernel k(2 * m + 1, 0.0);
  k[m] = 1.0;
  return k;
}

Kernel central_difference7() {
  return {-1.0 / 60.0, 9.0 / 60.0, -45.0 / 60.0, 0.0, 45.0 / 60.0, -9.0 / 60.0, 1.0 / 60.0};
}

std::size_t half_width_of(const Kernel& k) {
  return (k.size() - 1) / 2;
}

Kernel convolve(const Kernel& a, const Kernel& b) {
  Kernel out(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == 0.0) continue;
    for (std::size_t j = 0; j < b.size(); ++j) out[i + j] += a[i] * b[j];
  }
  return out;
}

Kernel widen(const Kernel& k, std::size_t m) {
  const std::size_t have = half_width_of(k);
  if (have >= m) return k;
  Kernel out(2 * m + 1, 0.0);
  std::copy(k.begin(), k.end(), out.begin() + static_cast<std::ptrdiff_t>(m - have));
  return out;
}

Kernel subtract(const Kernel& a, const Kernel& b) {
  const std::size_t m = std::max(half_width_of(a), half_width_of(b));
  Kernel out = widen(a, m);
  const Kernel wb = widen(b, m);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] -= wb[i];
  return out;
}

std::complex<double> response(const Kernel& k, double fraction) {
  const double w = 2.0 * kPi * fraction;
  const auto m = static_cast<double>(half_width_of(k));
  std::complex<double> sum = 0.0;
  // y[i] = sum_j k[j] x[i + j - m]: a tone e^{jwn} comes out times sum k[j] e^{jw(j - m)}.
  for (std::size_t j = 0; j < k.size(); ++j) {
    sum += k[j] * std::polar(1.0, w * (static_cast<double>(j) - m));
  }
  return sum;
}

Kernel least_squares_kernel(std::size_t m, double max_fraction, bool symmetric,
                            double (*desired)(double omega)) {
  // Symmetric: R(w) = c0 + 2 sum c_k cos(k w).  Odd: response = j * 2 sum c_k sin(k w)
  // (with kernel[m + k] = c_k = -kernel[m - k]).
  const std::size_t unknowns = symmetric ? m + 1 : m;
  const std::size_t points = 40 * (m + 1);
  Eigen::MatrixXd a(points, unknowns);
  Eigen::VectorXd d(points);
  for (std::size_t p = 0; p < points; ++p) {
    const double w =
        2.0 * kPi * max_fraction * (static_cast<double>(p) + 0.5) / static_cast<double>(points);
    d(p) = desired(w);
    for (std::size_t u = 0; u < unknowns; ++u) {
      if (symmetric) {
        a(p, u) = u == 0 ? 1.0 : 2.0 * std::cos(static_cast<double>(u) * w);
      } else {
        a(p, u) = 2.0 * std::sin(static_cast<double>(u + 1) * w);
      }
    }
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(d);
  Kernel kernel(2 * m + 1, 0.0);
  if (symmetric) {
    kernel[m] = c(0);
    for (std::size_t k = 1; k <= m; ++k) kernel[m + k] = kernel[m - k] = c(k);
  } else {
    for (std::size_t k = 1; k <= m; ++k) {
      kernel[m + k] = c(k - 1);
      kernel[m - k] = -c(k - 1);
    }
  }
  return kernel;
}

}  // namespace grindid::preprocess
