#include "grindid/report/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grindid::report {
namespace {

std::vector<double> finite_only(const std::vector<double>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (double v : values) {
    if (std::isfinite(v)) out.push_back(v);
  }
  return out;
}

// Continued fraction of the regularized incomplete beta function (modified Lentz).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1.0) < 1e-15) break;
  }
  return h;
}

double regularized_incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double student_t_cdf(double t, double dof) {
  const double tail = 0.5 * regularized_incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

}  // namespace

double finite_mean(const std::vector<double>& values) {
  double sum = 0.0;
  std::size_t n = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++n;
  }
  return n == 0 ? kNaN : sum / static_cast<double>(n);
}

double finite_sd(const std::vector<double>& values) {
  const std::vector<double> x = finite_only(values);
  if (x.size() < 2) return kNaN;
  const double m = finite_mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double integrated_autocorrelation_time(const std::vector<double>& values) {
  const std::vector<double> x = finite_only(values);
  const std::size_t n = x.size();
  if (n < 3) return 1.0;
  const double m = finite_mean(x);
  std::vector<double> centred(n);
  for (std::size_t i = 0; i < n; ++i) centred[i] = x[i] - m;
  // Autocovariances are computed lazily: the sum usually stops long before lag n.
  auto autocovariance = [&](std::size_t lag) {
    double s = 0.0;
    for (std::size_t i = 0; i + lag < n; ++i) s += centred[i] * centred[i + lag];
    return s / static_cast<double>(n);
  };
  const double gamma0 = autocovariance(0);
  if (!(gamma0 > 0.0)) return 1.0;
  double sum_pairs = 0.0;
  double previous_pair = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < n; k += 2) {
    double pair = autocovariance(k) + autocovariance(k + 1);
    if (pair <= 0.0) break;
    pair = std::min(pair, previous_pair);  // monotone: later pairs never add more
    sum_pairs += pair;
    previous_pair = pair;
  }
  const double tau = -1.0 + 2.0 * sum_pairs / gamma0;
  return std::clamp(tau, 1.0, static_cast<double>(n));
}

double student_t_quantile(double probability, double dof) {
  if (!(probability > 0.0 && probability < 1.0) || !(dof > 0.0)) {
    throw std::invalid_argument("student_t_quantile: probability must be in (0, 1), dof > 0");
  }
  if (probability == 0.5) return 0.0;
  if (probability < 0.5) return -student_t_quantile(1.0 - probability, dof);
  double lo = 0.0;
  double hi = 1.0;
  while (student_t_cdf(hi, dof) < probability && hi < 1e12) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanInterval mean_interval(const std::vector<double>& values, double confidence) {
  MeanInterval out;
  const std::vector<double> x = finite_only(values);
  out.count = x.size();
  if (x.empty()) return out;
  out.mean = finite_mean(x);
  if (x.size() < 2) return out;
  out.sd = finite_sd(x);
  out.autocorrelation_time = integrated_autocorrelation_time(x);
  out.effective_count = static_cast<double>(x.size()) / out.autocorrelation_time;
  const double dof = std::max(out.effective_count - 1.0, 1.0);
  const double t = student_t_quantile(0.5 + 0.5 * confidence, dof);
  out.half_width = t * out.sd / std::sqrt(out.effective_count);
  return out;
}

double percentile(std::vector<double> values, double p) {
  std::vector<double> x = finite_only(values);
  if (x.empty()) return kNaN;
  std::sort(x.begin(), x.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(x.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, x.size() - 1);
  const double frac = rank - static_cast<double>(below);
  return x[below] + frac * (x[above] - x[below]);
}

}  // namespace grindid::report
