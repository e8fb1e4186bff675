// Helpers of the preprocessing tests: run a Preprocessor over generated samples, and fit a sine
// of known frequency to a signal (amplitude and phase), so accuracy and timing are measured
// against the analytic signal rather than compared with stored numbers.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstddef>
#include <functional>
#include <vector>

#include "grindid/preprocess/preprocessor.hpp"

namespace grindid::preprocess::test {

constexpr double kTwoPi = 6.283185307179586;

// n samples at rate_hz; make(i, t) fills the channels of sample i at time t.
inline std::vector<ProcessedSample> run(const PreprocessConfig& config, std::size_t n,
                                        double rate_hz,
                                        const std::function<void(RawSample&)>& make) {
  Preprocessor p(config);
  std::vector<ProcessedSample> out;
  for (std::size_t i = 0; i < n; ++i) {
    RawSample s;
    s.time_s = static_cast<double>(i) / rate_hz;
    make(s);
    p.push(s);
    while (auto o = p.pop()) out.push_back(*o);
  }
  p.finish();
  while (auto o = p.pop()) out.push_back(*o);
  return out;
}

// y ~ c + Re(A e^{j w t}): the complex amplitude A of the tone at frequency_hz, fitted by least
// squares over the samples [from, to) (together with a constant and, when given, other tones
// that are also in the signal).
inline std::complex<double> fit_tone(const std::vector<double>& t, const std::vector<double>& y,
                                     double frequency_hz, std::size_t from, std::size_t to,
                                     const std::vector<double>& other_tones_hz = {}) {
  const std::size_t rows = to - from;
  const std::size_t tones = 1 + other_tones_hz.size();
  Eigen::MatrixXd a(rows, 1 + 2 * tones);
  Eigen::VectorXd b(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const double ti = t[from + r];
    a(r, 0) = 1.0;
    for (std::size_t k = 0; k < tones; ++k) {
      const double f = k == 0 ? frequency_hz : other_tones_hz[k - 1];
      a(r, 1 + 2 * k) = std::cos(kTwoPi * f * ti);
      a(r, 2 + 2 * k) = -std::sin(kTwoPi * f * ti);
    }
    b(r) = y[from + r];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  return {c(1), c(2)};
}

// The fields of the processed samples as vectors.
inline std::vector<double> times(const std::vector<ProcessedSample>& s) {
  std::vector<double> v;
  for (const auto& p : s) v.push_back(p.time_s);
  return v;
}
inline std::vector<double> positions(const std::vector<ProcessedSample>& s) {
  std::vector<double> v;
  for (const auto& p : s) v.push_back(p.penetration_m);
  return v;
}
inline std::vector<double> velocities(const std::vector<ProcessedSample>& s) {
  std::vector<double> v;
  for (const auto& p : s) v.push_back(p.velocity_mps);
  return v;
}
inline std::vector<double> forces(const std::vector<ProcessedSample>& s) {
  std::vector<double> v;
  for (const auto& p : s) v.push_back(p.force_n);
  return v;
}

}  // namespace grindid::preprocess::test
