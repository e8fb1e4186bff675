// The batch least-squares reference fit of a contact segment.
#include "grindid/analysis/batch_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace grindid::analysis {
namespace {

// A segment of Hunt-Crossley force with vibration in x and Gaussian force noise.
std::vector<estimation::ContactMeasurement> segment(double h, double b, double n, double noise_n,
                                                    unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double pi = std::acos(-1.0);
  std::vector<estimation::ContactMeasurement> data;
  for (int k = 0; k < 2048; ++k) {
    const double t = k / 512.0;
    const double w = 2.0 * pi * 53.75;
    const double x = 1.2e-3 + 0.2e-3 * std::sin(w * t);
    const double xdot = 0.2e-3 * w * std::cos(w * t);
    const double f = std::pow(x, n) * (h + b * xdot) + noise_n * gauss(rng);
    data.push_back({t, x, xdot, f});
  }
  return data;
}

TEST(BatchFit, RecoversAFixedExponentFitWithinItsSd) {
  const auto data = segment(1.79e4, 257.8, 1.0, 0.02, 3);
  const BatchFit fit = batch_fit(data, false, 1.0);
  EXPECT_EQ(fit.exponent, 1.0);
  EXPECT_EQ(fit.exponent_sd, 0.0);
  EXPECT_GT(fit.stiffness_sd, 0.0);
  EXPECT_GT(fit.damping_sd, 0.0);
  EXPECT_LT(std::abs(fit.stiffness - 1.79e4), 4.0 * fit.stiffness_sd);
  EXPECT_LT(std::abs(fit.damping - 257.8), 4.0 * fit.damping_sd);
  EXPECT_NEAR(fit.residual_sd, 0.02, 0.002);
}

TEST(BatchFit, FindsTheExponentWhenItIsFree) {
  const auto data = segment(6.0e5, 1.0e4, 1.5, 0.02, 4);
  const BatchFit fit = batch_fit(data, true, 1.0);
  EXPECT_GT(fit.exponent_sd, 0.0);
  EXPECT_LT(std::abs(fit.exponent - 1.5), 4.0 * fit.exponent_sd);
  EXPECT_NEAR(fit.stiffness / 6.0e5, 1.0, 0.05);
}

}  // namespace
}  // namespace grindid::analysis
