// Estimator-independent check that the simulated data carry the truth: ordinary least squares
// of F on [x^n, x^n x-dot] over each contact segment recovers h and b well inside the bar
// (1 % h, 10 % b), and a log-linear fit recovers n. If an estimator misses the bar on this
// data, the estimator (or its tuning) is the suspect, not the simulation.
// The fits use samples with F > 2 N: in log space the ramp-in/out samples near x = 0 carry
// large relative noise and high leverage, and bias an unweighted fit of n.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sim_test_support.hpp"

namespace grindid::sim {
namespace {

constexpr double kMinForceN = 2.0;

// Solves the 2x2 or 3x3 normal equations by Cramer's rule / Gaussian elimination.
std::vector<double> solve(std::vector<std::vector<double>> a, std::vector<double> y) {
  const std::size_t n = y.size();
  for (std::size_t col = 0; col < n; ++col) {
    for (std::size_t row = col + 1; row < n; ++row) {
      const double f = a[row][col] / a[col][col];
      for (std::size_t k = col; k < n; ++k) a[row][k] -= f * a[col][k];
      y[row] -= f * y[col];
    }
  }
  std::vector<double> x(n);
  for (std::size_t i = n; i-- > 0;) {
    double s = y[i];
    for (std::size_t k = i + 1; k < n; ++k) s -= a[i][k] * x[k];
    x[i] = s / a[i][i];
  }
  return x;
}

std::vector<double> least_squares(const std::vector<std::vector<double>>& rows,
                                  const std::vector<double>& y) {
  const std::size_t p = rows.front().size();
  std::vector<std::vector<double>> ata(p, std::vector<double>(p, 0.0));
  std::vector<double> aty(p, 0.0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t r = 0; r < p; ++r) {
      aty[r] += rows[i][r] * y[i];
      for (std::size_t c = 0; c < p; ++c) ata[r][c] += rows[i][r] * rows[i][c];
    }
  }
  return solve(ata, aty);
}

TEST(SimulatorIdentifiability, LeastSquaresRecoversTheTruthPerSegment) {
  for (double n : {1.0, 1.5}) {
    SimulationConfig config;
    config.exponent = n;
    const auto samples = test::run_all(config);
    for (int segment = 0; segment < static_cast<int>(config.levels.size()); ++segment) {
      std::vector<std::vector<double>> linear_rows, log_rows;
      std::vector<double> forces, log_forces;
      double h_true = 0.0, b_true = 0.0;
      for (const auto& s : samples) {
        if (s.segment != segment || s.penetration_m <= 1e-6 || s.force_n <= kMinForceN) continue;
        const double xn = std::pow(s.penetration_m, n);
        linear_rows.push_back({xn, xn * s.velocity_mps});
        forces.push_back(s.force_n);
        // log F = log h + n log x + log(1 + (b/h) x-dot), the last term ~ (b/h) x-dot.
        log_rows.push_back({1.0, std::log(s.penetration_m), s.velocity_mps});
        log_forces.push_back(std::log(s.force_n));
        h_true = s.true_stiffness;
        b_true = s.true_damping;
      }
      const auto hb = least_squares(linear_rows, forces);
      const auto log_fit = least_squares(log_rows, log_forces);
      std::printf("n=%.1f P=%4.0f W: LS h %.1f (%+.3f %%) b %.2f (%+.2f %%) | log-LS n %.5f\n", n,
                  config.levels[segment].power_w, hb[0], 100 * (hb[0] / h_true - 1), hb[1],
                  100 * (hb[1] / b_true - 1), log_fit[1]);
      EXPECT_NEAR(hb[0], h_true, 0.001 * h_true) << "n=" << n << " segment " << segment;
      EXPECT_NEAR(hb[1], b_true, 0.10 * b_true) << "n=" << n << " segment " << segment;
      EXPECT_NEAR(log_fit[1], n, 0.001 * n) << "n=" << n << " segment " << segment;
    }
  }
}

}  // namespace
}  // namespace grindid::sim
