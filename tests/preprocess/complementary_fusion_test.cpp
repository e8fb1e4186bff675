// The fusion pair: exactly complementary, and its integration of the acceleration accurate at
// the vibration frequencies.
#include "grindid/preprocess/complementary_fusion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>

namespace grindid::preprocess {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kRate = 512.0;

TEST(ComplementaryFusion, LowAndHighBandsSumToOneAtEveryFrequency) {
  const ComplementaryFusion f = design_complementary_fusion(kRate, 2.0);
  // Tap by tap, L + H is the identity...
  const Kernel sum = subtract(f.low, subtract(identity_kernel(0), f.high_identity));
  double worst_tap = 0.0;
  for (double c : sum) worst_tap = std::max(worst_tap, std::abs(c));
  EXPECT_LT(worst_tap, 1e-12);
  // ... so the responses sum to 1 everywhere, and each band does its job.
  double worst = 0.0;
  for (double hz = 0.0; hz <= 256.0; hz += 0.25) {
    const auto l = response(f.low, hz / kRate);
    const auto h = response(f.high_identity, hz / kRate);
    worst = std::max(worst, std::abs(l + h - 1.0));
    if (hz <= 0.5) EXPECT_NEAR(std::abs(l), 1.0, 1e-3) << hz;
    if (hz >= 4.0) EXPECT_LT(std::abs(l), 5e-4) << hz;
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(ComplementaryFusion, IntegratesTheAccelerationAtTheVibrationFrequencies) {
  const ComplementaryFusion f = design_complementary_fusion(kRate, 2.0);
  for (double hz : {17.0, 22.0, 40.0, 53.75, 60.0, 100.0}) {
    const double w = kTwoPi * hz;
    // x = a / (-w^2), x-dot = a / (j w): relative complex error of each.
    const auto x = response(f.high, hz / kRate) * (-w * w);
    const auto v = response(f.high_rate, hz / kRate) * std::complex<double>(0.0, w);
    EXPECT_LT(std::abs(x - 1.0), 1e-5) << hz << " Hz: x gain " << std::abs(x);
    EXPECT_LT(std::abs(v - 1.0), 1e-5) << hz << " Hz: x-dot gain " << std::abs(v);
  }
  // The velocity gain at the wheel frequency, for the record (a trapezoid: -3.6 %).
  const double w = kTwoPi * 53.75;
  const auto v = response(f.high_rate, 53.75 / kRate) * std::complex<double>(0.0, w);
  std::cout << "x-dot gain error at 53.75 Hz: " << (std::abs(v) - 1.0) * 100.0 << " %, phase "
            << std::arg(v) << " rad\n";
}

TEST(ComplementaryFusion, AConstantAccelerationBiasLeavesNoTrace) {
  const ComplementaryFusion f = design_complementary_fusion(kRate, 2.0);
  double x = 0.0, v = 0.0;
  for (double c : f.high) x += c;
  for (double c : f.high_rate) v += c;
  // 1 g of bias: below a nanometre and a nanometre per second.
  EXPECT_LT(std::abs(x * 9.81), 1e-9);
  EXPECT_LT(std::abs(v * 9.81), 1e-9);
}

TEST(ComplementaryFusion, RejectsACrossoverOutOfRange) {
  EXPECT_THROW(design_complementary_fusion(kRate, 0.0), std::invalid_argument);
  EXPECT_THROW(design_complementary_fusion(kRate, 60.0), std::invalid_argument);
}

}  // namespace
}  // namespace grindid::preprocess
