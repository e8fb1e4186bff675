#include "grindid/analysis/batch_fit.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace grindid::analysis {

using estimation::ContactMeasurement;

namespace {

// Linear fit of [h, b] for a given n; returns the residual sum of squares.
double fit_linear(const std::vector<ContactMeasurement>& data, double n, double& h, double& b) {
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (const auto& m : data) {
    const double xn = std::pow(m.penetration_m, n);
    const Eigen::Vector2d phi(xn, xn * m.velocity_mps);
    normal += phi * phi.transpose();
    rhs += phi * m.force_n;
  }
  const Eigen::Vector2d theta = normal.ldlt().solve(rhs);
  h = theta(0);
  b = theta(1);
  double rss = 0.0;
  for (const auto& m : data) {
    const double xn = std::pow(m.penetration_m, n);
    const double r = m.force_n - xn * (h + b * m.velocity_mps);
    rss += r * r;
  }
  return rss;
}

}  // namespace

BatchFit batch_fit(const std::vector<ContactMeasurement>& data, bool estimate_exponent,
                   double fixed_n, double n_lo, double n_hi) {
  BatchFit fit;
  double n = fixed_n;
  if (estimate_exponent) {
    const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = n_lo, d = n_hi;
    double h = 0.0, b = 0.0;
    for (int k = 0; k < 80 && d - a > 1e-9; ++k) {
      const double c1 = d - ratio * (d - a);
      const double c2 = a + ratio * (d - a);
      if (fit_linear(data, c1, h, b) < fit_linear(data, c2, h, b)) {
        d = c2;
      } else {
        a = c1;
      }
    }
    n = 0.5 * (a + d);
  }
  const double rss = fit_linear(data, n, fit.stiffness, fit.damping);
  fit.exponent = n;
  const int p = estimate_exponent ? 3 : 2;
  const double variance = rss / static_cast<double>(data.size() - p);
  fit.residual_sd = std::sqrt(variance);
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  for (const auto& m : data) {
    const double xn = std::pow(m.penetration_m, n);
    const double model = xn * (fit.stiffness + fit.damping * m.velocity_mps);
    const Eigen::Vector3d j(xn, xn * m.velocity_mps, model * std::log(m.penetration_m));
    normal += j * j.transpose();
  }
  if (estimate_exponent) {
    const Eigen::Matrix3d cov = variance * normal.inverse();
    fit.stiffness_sd = std::sqrt(cov(0, 0));
    fit.damping_sd = std::sqrt(cov(1, 1));
    fit.exponent_sd = std::sqrt(cov(2, 2));
  } else {
    const Eigen::Matrix2d cov = variance * normal.topLeftCorner<2, 2>().inverse();
    fit.stiffness_sd = std::sqrt(cov(0, 0));
    fit.damping_sd = std::sqrt(cov(1, 1));
  }
  return fit;
}

}  // namespace grindid::analysis
