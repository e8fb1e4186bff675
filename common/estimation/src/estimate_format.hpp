// Small utilities shared by the estimator implementations.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace grindid::estimation::detail {

template <int N>
Eigen::Matrix<double, N, N> checked_square(const Eigen::MatrixXd& P) {
  if (P.rows() != N || P.cols() != N) {
    throw std::invalid_argument("covariance: expected a " + std::to_string(N) + "x" +
                                std::to_string(N) + " matrix");
  }
  return P;
}

// Branch-free so the compiler can keep it in a vector register.
inline double sd_from_variance(double variance) {
  return std::sqrt(std::max(variance, 0.0));
}

// Compact number formatting for summary() lines.
inline std::string number(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

}  // namespace grindid::estimation::detail
