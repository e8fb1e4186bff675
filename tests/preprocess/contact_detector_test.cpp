// Contact detection on the tared force and the penetration: hysteresis and minimum duration.
#include "grindid/preprocess/contact_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace grindid::preprocess {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRate = 1000.0;

struct Step {
  double force_n;
  int samples;
};

// Feeds the force steps (x unknown) and returns the state after each sample.
std::vector<bool> feed(ContactDetector& d, const std::vector<Step>& steps) {
  std::vector<bool> states;
  int i = 0;
  for (const Step& s : steps) {
    for (int k = 0; k < s.samples; ++k, ++i) states.push_back(d.update(i / kRate, kNaN, s.force_n));
  }
  return states;
}

ContactRule hysteresis_rule() {
  ContactRule r;
  r.min_force_n = 2.0;
  r.release_force_n = 1.0;
  r.min_duration_s = 0.0095;  // 10 samples at 1 kHz (a little less: no rounding issue)
  return r;
}

TEST(ContactDetector, HysteresisAndMinimumDuration) {
  ContactDetector d(hysteresis_rule());
  const auto s = feed(d, {{0.0, 20},
                          {1.5, 20},    // 20: between the thresholds: still off
                          {2.5, 5},     // 40: a 5 ms spike: shorter than 10 ms, ignored
                          {1.5, 20},    // 45
                          {2.5, 30},    // 65: on after 10 ms, at 75
                          {1.5, 30},    // 95: above the release level: stays on
                          {0.5, 5},     // 125: a 5 ms dip: stays on
                          {1.5, 20},    // 130
                          {0.5, 30}});  // 150: off after 10 ms, at 160
  for (int i = 0; i < 75; ++i) EXPECT_FALSE(s[i]) << i;
  for (int i = 75; i < 160; ++i) EXPECT_TRUE(s[i]) << i;
  for (int i = 160; i < 180; ++i) EXPECT_FALSE(s[i]) << i;
  EXPECT_DOUBLE_EQ(d.last_change_s(), 0.160);
}

TEST(ContactDetector, PenetrationBelowTheMinimumEndsTheContact) {
  ContactRule r = hysteresis_rule();
  r.min_penetration_m = 1e-6;
  r.min_duration_s = 0.0;
  ContactDetector d(r);
  EXPECT_FALSE(d.update(0.000, 0.0, 5.0));  // force without penetration: not in contact
  EXPECT_TRUE(d.update(0.001, 2e-6, 5.0));
  EXPECT_TRUE(d.update(0.002, 2e-6, 1.2));   // hysteresis on the force
  EXPECT_FALSE(d.update(0.003, 5e-7, 1.2));  // the tool left the workpiece
  EXPECT_FALSE(d.update(0.004, 2e-6, 1.5));  // needs the on-threshold again
  EXPECT_TRUE(d.update(0.005, 2e-6, 2.1));
}

TEST(ContactDetector, WithoutHysteresisItIsThePerSampleRule) {
  ContactRule r;  // release = min force, no minimum duration
  ContactDetector d(r);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-2e-6, 4e-6), f(-1.0, 2.0);
  for (int i = 0; i < 2000; ++i) {
    const double xi = x(rng), fi = f(rng);
    ASSERT_EQ(d.update(i / kRate, xi, fi), xi > r.min_penetration_m && fi > r.min_force_n) << i;
  }
}

}  // namespace
}  // namespace grindid::preprocess
