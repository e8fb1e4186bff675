// Accuracy of the velocity derived from penetration, on known sinusoids.
#include "grindid/preprocess/velocity_differentiator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace grindid::preprocess {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kRate = 512.0;

std::vector<double> differentiate(const std::vector<double>& t, const std::vector<double>& x,
                                  double cutoff_hz) {
  VelocityDifferentiator d(cutoff_hz);
  std::vector<double> v;
  for (std::size_t i = 0; i < t.size(); ++i) {
    d.push(t[i], x[i]);
    while (auto value = d.pop()) v.push_back(*value);
  }
  d.finish();
  while (auto value = d.pop()) v.push_back(*value);
  return v;
}

struct Tone {
  double amplitude;
  double frequency_hz;
};

// Worst error away from the ends, relative to the peak velocity.
double worst_relative_error(const std::vector<Tone>& tones, double cutoff_hz, std::size_t n,
                            std::size_t margin) {
  std::vector<double> t(n), x(n), v_true(n);
  double peak = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = i / kRate;
    for (const Tone& tone : tones) {
      const double w = kTwoPi * tone.frequency_hz;
      x[i] += tone.amplitude * std::sin(w * t[i] + 0.3);
      v_true[i] += tone.amplitude * w * std::cos(w * t[i] + 0.3);
    }
  }
  for (const Tone& tone : tones) peak += tone.amplitude * kTwoPi * tone.frequency_hz;
  const auto v = differentiate(t, x, cutoff_hz);
  EXPECT_EQ(v.size(), n);
  double worst = 0.0;
  for (std::size_t i = margin; i + margin < n; ++i) {
    worst = std::max(worst, std::abs(v[i] - v_true[i]) / peak);
  }
  return worst;
}

TEST(VelocityDifferentiator, AccurateAtTheWheelAndRobotFrequencies) {
  for (double f : {5.0, 22.0, 53.75}) {
    EXPECT_LT(worst_relative_error({{1e-4, f}}, 100.0, 2048, 40), 2e-3) << f << " Hz";
  }
  EXPECT_LT(worst_relative_error({{1e-4, 53.75}, {3e-4, 22.0}}, 100.0, 2048, 40), 2e-3);
}

TEST(VelocityDifferentiator, WithoutLowPassStillAccurate) {
  // Cutoff above 0.4 * rate disables the low-pass: the 7-point difference alone.
  EXPECT_LT(worst_relative_error({{1e-4, 53.75}}, 1000.0, 2048, 5), 2e-3);
}

TEST(VelocityDifferentiator, EndsAreFiniteAndNotFarOff) {
  // Shortened windows at both ends: a slow tone is still followed closely.
  std::vector<double> t(600), x(600);
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = i / kRate;
    x[i] = 1e-3 * std::sin(kTwoPi * 2.0 * t[i]);
  }
  const auto v = differentiate(t, x, 100.0);
  ASSERT_EQ(v.size(), t.size());
  const double peak = 1e-3 * kTwoPi * 2.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    ASSERT_TRUE(std::isfinite(v[i]));
    EXPECT_NEAR(v[i], peak * std::cos(kTwoPi * 2.0 * t[i]), 0.01 * peak) << i;
  }
}

TEST(VelocityDifferentiator, LowPassReducesNoise) {
  // 1 um white noise on x: the 7-point difference alone gives ~0.56 mm/s rms at 512 Hz.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-6);
  std::vector<double> t(4096), x(4096);
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = i / kRate;
    x[i] = noise(rng);
  }
  const auto filtered = differentiate(t, x, 100.0);
  const auto unfiltered = differentiate(t, x, 1000.0);
  const auto rms = [](const std::vector<double>& v) {
    double s = 0.0;
    for (std::size_t i = 50; i + 50 < v.size(); ++i) s += v[i] * v[i];
    return std::sqrt(s / (v.size() - 100));
  };
  EXPECT_LT(rms(filtered), 0.5 * rms(unfiltered));
  EXPECT_LT(rms(filtered), 2.5e-4);
}

TEST(VelocityDifferentiator, HalfWidthStaysBoundedAtAnAbsurdRate) {
  // The length at 1e300 Hz does not fit a size_t: it must be bounded before the conversion.
  const std::size_t bounded = VelocityDifferentiator::filter_half_width_for(100.0, 1.0e300);
  EXPECT_EQ(bounded, VelocityDifferentiator::filter_half_width_for(100.0, 1.0e9));
  EXPECT_GT(bounded, VelocityDifferentiator::filter_half_width_for(100.0, 1000.0));
}

TEST(VelocityDifferentiator, RejectsBadCutoff) {
  EXPECT_THROW(VelocityDifferentiator(0.0), std::invalid_argument);
  EXPECT_THROW(VelocityDifferentiator(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace grindid::preprocess
