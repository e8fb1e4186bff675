// The damping shift detector (damping_shift_detector.hpp): a step of b alone, invisible in the
// mean of the innovations, reopens b within two seconds, while a long steady contact raises
// no alarm; and every estimator then follows the step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "algorithm_params.hpp"
#include "contact_signal.hpp"
#include "grindid/estimation/damping_shift_detector.hpp"

namespace grindid::estimation::testing {
namespace {

// Innovations = db * d + white noise, with d a two-tone vibration like the cell's.
struct Synthetic {
  std::mt19937_64 rng{5};
  std::normal_distribution<double> normal{0.0, 1.0};
  double t = 0.0;
  double regressor() {
    t += 1.0 / 512.0;
    return 1.2e-3 * (0.034 * std::cos(2 * kPi * 53.75 * t) + 0.041 * std::cos(2 * kPi * 22 * t));
  }
};

TEST(DampingShiftDetector, StaysQuietOnWhiteInnovationsForTwoHours) {
  DampingShiftDetector detector;
  Synthetic s;
  int alarms = 0;
  for (int k = 0; k < 2 * 60 * 60 * 512; ++k)
    alarms += detector.observe(0.025 * s.normal(s.rng), s.regressor());
  EXPECT_EQ(alarms, 0);
}

TEST(DampingShiftDetector, ConfirmsAStepOfBWithinTwoSecondsAndSizesIt) {
  DampingShiftDetector detector;
  Synthetic s;
  for (int k = 0; k < 5 * 512; ++k)
    ASSERT_FALSE(detector.observe(0.025 * s.normal(s.rng), s.regressor()));
  const double db = 115.0;  // +45 % of b = 257.8
  int delay = -1;
  for (int k = 0; k < 5 * 512; ++k) {
    const double d = s.regressor();
    if (detector.observe(db * d + 0.025 * s.normal(s.rng), d)) {
      delay = k;
      break;
    }
  }
  ASSERT_GE(delay, 0) << "no alarm within 5 s";
  EXPECT_LT(delay, 2 * 512) << "samples";
  // The GLR size runs high (see the header), never low.
  EXPECT_GT(detector.shift(), 0.8 * db);
  EXPECT_LT(detector.shift(), 1.6 * db);
}

TEST(DampingShiftDetector, IgnoresALevelShiftThatIsNotCorrelatedWithTheRegressor) {
  DampingShiftDetector detector;
  Synthetic s;
  int alarms = 0;
  for (int k = 0; k < 60 * 512; ++k) {
    const double level = (k / 512) % 2 == 0 ? 0.0 : 0.05;  // a square wave of 2 sd
    alarms += detector.observe(level + 0.025 * s.normal(s.rng), s.regressor());
  }
  EXPECT_EQ(alarms, 0);
}

class DampingShift : public ::testing::TestWithParam<AlgorithmAndExponent> {};

TEST_P(DampingShift, AStepOfBAloneIsDetectedAndFollowedAndSteadyContactIsLeftAlone) {
  const auto& [algorithm, n] = GetParam();
  const Truth before{1.79e4, 257.8, n};
  const Truth after{1.79e4, 373.2, n};
  SignalSpec spec;
  spec.mean_force_n = 30.0;
  ContactSignal signal(41, spec);
  std::vector<ContactMeasurement> data;
  signal.contact(data, before, 30.0);
  const std::size_t step = data.size();
  signal.contact(data, after, 10.0);
  auto estimator = make_estimator(config_for(algorithm, n));
  // The first seconds converge from the default initial state (the level detector may fire);
  // the 20 s after that are steady.
  std::size_t i = 0;
  for (; i < 10 * 512; ++i) estimator->update(data[i]);
  const auto settled_reopens = estimator->counters().reopened;
  for (; i < step; ++i) estimator->update(data[i]);
  EXPECT_EQ(estimator->counters().reopened, settled_reopens) << "false alarm in steady contact";
  std::vector<Estimate> estimates;
  for (; i < data.size(); ++i) estimates.push_back(estimator->update(data[i]));
  EXPECT_GT(estimator->counters().reopened, settled_reopens) << "the step of b was not detected";
  const Estimate settled = settled_mean(estimates, 0, estimates.size());
  EXPECT_LT(relative_error(settled.damping, after.damping), 0.10) << settled.damping;
  EXPECT_LT(relative_error(settled.stiffness, after.stiffness), 0.01);
  if (estimates_exponent(algorithm)) {
    EXPECT_LT(relative_error(settled.exponent, n), 0.01);
  }
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, DampingShift, every_algorithm_at_both_exponents(),
                         algorithm_and_exponent_name);

}  // namespace
}  // namespace grindid::estimation::testing
