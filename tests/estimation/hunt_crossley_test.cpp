#include "grindid/estimation/hunt_crossley.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace grindid::estimation {
namespace {

TEST(HuntCrossley, IsZeroOutsideContact) {
  EXPECT_EQ(hunt_crossley_force(1e4, 100, 1.5, 0.0, 0.1), 0.0);
  EXPECT_EQ(hunt_crossley_force(1e4, 100, 1.5, -1e-3, 0.1), 0.0);
}

TEST(HuntCrossley, MatchesTheModelForAnyExponent) {
  for (double n : {1.0, 1.5, 2.0, 1.23}) {
    const double x = 1.3e-3;
    const double v = -0.04;
    const double expected = 1.7e4 * std::pow(x, n) + 250.0 * std::pow(x, n) * v;
    EXPECT_NEAR(hunt_crossley_force(1.7e4, 250.0, n, x, v), expected, 1e-12 * expected) << n;
    EXPECT_NEAR(penetration_power(x, n), std::pow(x, n), 1e-15 * std::pow(x, n)) << n;
  }
}

}  // namespace
}  // namespace grindid::estimation
