// The prior of the fixed-exponent filters (ukf, rls), in one place: the scaled state
// [h/h0, b/b0] and, with estimate_force_offset (N = 3), the offset f0 in N, starting at 0.
#pragma once

#include <Eigen/Core>

#include "estimators.hpp"

namespace grindid::estimation::detail {

template <int N>
Eigen::Matrix<double, N, 1> fixed_exponent_initial_state(const EstimatorConfig& c, double h0,
                                                         double b0) {
  static_assert(N == 2 || N == 3, "[h/h0, b/b0] or [h/h0, b/b0, f0]");
  Eigen::Matrix<double, N, 1> s = Eigen::Matrix<double, N, 1>::Zero();
  s(0) = c.initial_stiffness / h0;
  s(1) = c.initial_damping / b0;
  return s;
}

template <int N>
Eigen::Matrix<double, N, N> fixed_exponent_initial_covariance(const EstimatorConfig& c, double h0,
                                                              double b0) {
  static_assert(N == 2 || N == 3, "[h/h0, b/b0] or [h/h0, b/b0, f0]");
  Eigen::Matrix<double, N, 1> variance;
  variance(0) = square(c.initial_stiffness_sd / h0);
  variance(1) = square(c.initial_damping_sd / b0);
  if constexpr (N == 3) variance(2) = square(c.initial_force_offset_sd);
  return variance.asDiagonal();
}

}  // namespace grindid::estimation::detail
