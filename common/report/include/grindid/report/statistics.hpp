// Summary statistics for autocorrelated series. Consecutive recursive estimates at 512 Hz are
// far from independent, so confidence intervals divide by an effective sample size
// n_eff = n / tau, tau being the integrated autocorrelation time, instead of by n.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace grindid::report {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Mean of a series with a confidence interval that accounts for autocorrelation.
struct MeanInterval {
  std::size_t count = 0;  // finite values used
  double mean = kNaN;
  double sd = kNaN;                    // sample standard deviation of the values themselves
  double autocorrelation_time = kNaN;  // tau >= 1
  double effective_count = kNaN;       // n / tau
  double half_width = kNaN;            // t(df = n_eff - 1, floored at 1) * sd / sqrt(n_eff)

  double lower() const { return mean - half_width; }
  double upper() const { return mean + half_width; }
  bool contains(double value) const { return value >= lower() && value <= upper(); }
  // True when the interval lies entirely on one side of zero (a significant difference).
  bool excludes_zero() const { return count > 1 && (lower() > 0.0 || upper() < 0.0); }
};

double finite_mean(const std::vector<double>& values);
double finite_sd(const std::vector<double>& values);  // sample sd (n - 1), NaN below 2 values

// Integrated autocorrelation time by Geyer's initial monotone sequence estimator: sums
// autocovariance pairs while they stay positive and non-increasing. Returns 1 for fewer than
// three values or a constant series; never below 1 (anti-correlation is not credited).
double integrated_autocorrelation_time(const std::vector<double>& values);

// Inverse CDF of Student's t distribution for non-integer degrees of freedom (> 0).
double student_t_quantile(double probability, double degrees_of_freedom);

// Mean, sd and the two-sided `confidence` interval of the finite values.
MeanInterval mean_interval(const std::vector<double>& values, double confidence);

// Linear-interpolated percentile (p in [0, 100]) of the finite values; NaN when none.
double percentile(std::vector<double> values, double p);

}  // namespace grindid::report
