#include "grindid/report/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace grindid::report {
namespace {

std::vector<double> ar1(std::size_t n, double phi, std::mt19937_64& rng, double mean = 0.0) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> x(n);
  double e = gauss(rng) / std::sqrt(1 - phi * phi);
  for (auto& v : x) {
    e = phi * e + gauss(rng);
    v = mean + e;
  }
  return x;
}

TEST(StudentT, MatchesTabulatedQuantiles) {
  EXPECT_NEAR(student_t_quantile(0.975, 1.0), 12.7062, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 10.0), 2.2281, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.995, 5.0), 4.0321, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.95996, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.025, 10.0), -2.2281, 1e-3);
  EXPECT_THROW(student_t_quantile(1.0, 3.0), std::invalid_argument);
}

TEST(AutocorrelationTime, IsOneForIndependentValues) {
  std::mt19937_64 rng(1);
  const double tau = integrated_autocorrelation_time(ar1(20000, 0.0, rng));
  EXPECT_LT(tau, 1.2);
  EXPECT_GE(tau, 1.0);
}

TEST(AutocorrelationTime, MatchesTheAr1Formula) {
  // For AR(1), tau = (1 + phi) / (1 - phi) = 19 at phi = 0.9.
  std::mt19937_64 rng(2);
  const double tau = integrated_autocorrelation_time(ar1(40000, 0.9, rng));
  EXPECT_NEAR(tau, 19.0, 4.0);
}

TEST(AutocorrelationTime, ConstantSeriesCountsEveryValue) {
  EXPECT_DOUBLE_EQ(integrated_autocorrelation_time(std::vector<double>(100, 3.0)), 1.0);
}

TEST(MeanInterval, CoversTheTrueMeanOfAutocorrelatedSeriesAtAboutTheLevel) {
  std::mt19937_64 rng(3);
  int covered = 0;
  int naive_covered = 0;
  const int trials = 300;
  for (int k = 0; k < trials; ++k) {
    const auto x = ar1(1000, 0.95, rng, 5.0);
    const MeanInterval m = mean_interval(x, 0.95);
    if (m.contains(5.0)) ++covered;
    // The naive interval (n instead of n_eff) is far too narrow: the reason for n_eff.
    if (std::fabs(m.mean - 5.0) < 1.96 * m.sd / std::sqrt(1000.0)) ++naive_covered;
    EXPECT_LT(m.effective_count, 200.0);
  }
  EXPECT_GT(covered, static_cast<int>(0.85 * trials));
  EXPECT_LT(covered, trials);
  EXPECT_LT(naive_covered, static_cast<int>(0.6 * trials));
}

TEST(MeanInterval, IgnoresNonFiniteValuesAndHandlesTinyInputs) {
  const MeanInterval m = mean_interval({1.0, NAN, 3.0, INFINITY}, 0.95);
  EXPECT_EQ(m.count, 2u);
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_TRUE(m.contains(2.0));
  EXPECT_TRUE(std::isnan(mean_interval({}, 0.95).mean));
  EXPECT_TRUE(std::isnan(mean_interval({4.0}, 0.95).half_width));
}

TEST(MeanInterval, ExcludesZeroOnlyForClearShifts) {
  std::mt19937_64 rng(4);
  EXPECT_TRUE(mean_interval(ar1(2000, 0.5, rng, 1.0), 0.95).excludes_zero());
  EXPECT_FALSE(mean_interval(ar1(2000, 0.5, rng, 0.0), 0.999).excludes_zero());
}

TEST(Percentile, Interpolates) {
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 50.0), 2.5);
  EXPECT_DOUBLE_EQ(percentile({5, 1, 3}, 100.0), 5.0);
  EXPECT_DOUBLE_EQ(percentile({5, 1, 3}, 0.0), 1.0);
}

}  // namespace
}  // namespace grindid::report
