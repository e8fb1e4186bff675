// Accuracy on synthetic contact data with known truth: the issue-2 bar (settled mean of the
// last 20 % of a 10 s contact within 1 % of h, 10 % of b, and 1 % of n where estimated), for
// n = 1 and n = 1.5, from the default initial state; carry-over between contact segments; and
// tracking of step changes.
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "algorithm_params.hpp"
#include "contact_signal.hpp"

namespace grindid::estimation::testing {
namespace {

std::vector<Estimate> run(Estimator& estimator, const std::vector<ContactMeasurement>& data) {
  std::vector<Estimate> out;
  out.reserve(data.size());
  for (const auto& m : data) out.push_back(estimator.update(m));
  return out;
}

void expect_within_bar(const Estimate& settled, const Truth& truth, const std::string& algorithm,
                       const std::string& what) {
  EXPECT_LT(relative_error(settled.stiffness, truth.stiffness), 0.01)
      << what << ": h " << settled.stiffness << " vs " << truth.stiffness;
  EXPECT_LT(relative_error(settled.damping, truth.damping), 0.10)
      << what << ": b " << settled.damping << " vs " << truth.damping;
  if (estimates_exponent(algorithm)) {
    EXPECT_LT(relative_error(settled.exponent, truth.exponent), 0.01)
        << what << ": n " << settled.exponent << " vs " << truth.exponent;
  } else {
    EXPECT_EQ(settled.exponent, truth.exponent);
  }
}

class Convergence : public ::testing::TestWithParam<AlgorithmAndExponent> {};

TEST_P(Convergence, SettlesWithinTheBarFromTheDefaultInitialState) {
  const auto& [algorithm, n] = GetParam();
  const Truth truth{1.64e4, 222.2, n};
  std::vector<ContactMeasurement> data;
  ContactSignal signal(11);
  signal.gap(data, 0.5);
  const std::size_t in_air = data.size();
  signal.engage(data, truth, 0.5);
  const std::size_t begin = data.size();
  signal.contact(data, truth, 10.0);
  const std::size_t end = data.size();

  auto estimator = make_estimator(config_for(algorithm, n));
  const auto estimates = run(*estimator, data);
  expect_within_bar(settled_mean(estimates, begin, end), truth, algorithm, "10 s contact");
  EXPECT_GE(estimator->counters().skipped, in_air);
  EXPECT_GT(estimator->counters().updates, 0.95 * double(end - begin));
}

TEST_P(Convergence, SettlesWithinTheBarWhenContactStartsAtFullDepth) {
  // No engagement ramp: the data show only the +-0.4 mm vibration around x0. At n = 1.5
  // (x0 ~ 11 mm) that says little about n: after 10 s sd(n) ~ 1.1e-3, which at ln x ~ -4.5 is
  // ~0.5 % of h (one sd), so 20 s are allowed and the settled window is the second half.
  const auto& [algorithm, n] = GetParam();
  const Truth truth{1.64e4, 222.2, n};
  std::vector<ContactMeasurement> data;
  ContactSignal signal(12);
  signal.contact(data, truth, 20.0);
  auto estimator = make_estimator(config_for(algorithm, n));
  const auto estimates = run(*estimator, data);
  expect_within_bar(settled_mean(estimates, data.size() / 2, data.size()), truth, algorithm,
                    "20 s contact");
}

TEST_P(Convergence, CarriesOverBetweenContactSegmentsOfRisingPower) {
  const auto& [algorithm, n] = GetParam();
  // The paper's Table 2 (UKF column) with forces rising with power, as in the grinding demo.
  const std::vector<std::pair<Truth, double>> levels = {{{1.64e4, 222.2, n}, 20.0},
                                                        {{1.79e4, 257.8, n}, 30.0},
                                                        {{1.83e4, 310.2, n}, 40.0},
                                                        {{1.97e4, 346.8, n}, 50.0},
                                                        {{2.19e4, 373.2, n}, 60.0}};
  auto estimator = make_estimator(config_for(algorithm, n));
  std::vector<ContactMeasurement> data;
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    SignalSpec spec;
    spec.mean_force_n = levels[i].second;
    ContactSignal signal(100 + i, spec);
    signal.gap(data, 2.0);
    signal.engage(data, levels[i].first, 0.5);
    const std::size_t begin = data.size();
    signal.contact(data, levels[i].first, 10.0);
    segments.emplace_back(begin, data.size());
    signal.disengage(data, levels[i].first, 0.5);
  }
  const auto estimates = run(*estimator, data);
  for (std::size_t i = 0; i < levels.size(); ++i) {
    expect_within_bar(settled_mean(estimates, segments[i].first, segments[i].second),
                      levels[i].first, algorithm, "segment " + std::to_string(i));
  }
}

TEST_P(Convergence, TracksAStepChangeOfStiffnessAndDamping) {
  const auto& [algorithm, n] = GetParam();
  const Truth before{1.64e4, 222.2, n};
  const Truth after{1.97e4, 346.8, n};
  const double x0 = std::pow(20.0 / before.stiffness, 1.0 / n);
  std::vector<ContactMeasurement> data;
  ContactSignal signal(21);
  signal.contact_at(data, before, 10.0, x0);
  const std::size_t step = data.size();
  signal.contact_at(data, after, 10.0, x0);  // same penetration: the force jumps by 20 %
  auto estimator = make_estimator(config_for(algorithm, n));
  const auto estimates = run(*estimator, data);

  expect_within_bar(settled_mean(estimates, 0, step), before, algorithm, "before the step");
  expect_within_bar(settled_mean(estimates, step, data.size()), after, algorithm, "after the step");
  // With n fixed, h follows within half a second. Where n is estimated, a force jump at
  // constant x is first shared between h and n (only the vibration tells them apart), so h
  // needs a few seconds.
  const double delay_s = estimates_exponent(algorithm) ? 5.0 : 0.5;
  const auto delay = static_cast<std::size_t>(delay_s * 512);
  EXPECT_LT(relative_error(estimates[step + delay].stiffness, after.stiffness), 0.01);
}

// A step of b alone: damping_shift_test.cpp.

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, Convergence, every_algorithm_at_both_exponents(),
                         algorithm_and_exponent_name);

}  // namespace
}  // namespace grindid::estimation::testing
