// Each motion path of the Preprocessor against analytic sines: the complementary fusion
// (acceleration + displacement gauge), acceleration + nominal depth, displacement only, and
// decimation of a faster sensor with an out-of-band tone. The wheel (53.75 Hz) and a robot mode
// (17 Hz) are the frequencies whose amplitude and phase the damping estimate depends on.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>

#include "preprocess_test_support.hpp"

namespace grindid::preprocess {
namespace {

using test::fit_tone;
using test::kTwoPi;

constexpr double kRate = 512.0;
constexpr double kDepth = 1.0e-3;  // static depth of cut, m

struct Tone {
  double amplitude_m, frequency_hz, phase;
  double x(double t) const { return amplitude_m * std::sin(w() * t + phase); }
  double v(double t) const { return amplitude_m * w() * std::cos(w() * t + phase); }
  double a(double t) const { return -w() * w() * x(t); }
  double w() const { return kTwoPi * frequency_hz; }
};

const Tone kRobot{5.0e-6, 17.0, 0.4};
const Tone kWheel{2.0e-6, 53.75, 1.1};
const Tone kFeed{2.0e-4, 0.3, 0.0};  // a slow change of depth, inside the gauge's band

// What a ~5 Hz first-order depth gauge reports of a tone: gain and lag of 1 / (1 + j f / 5).
Tone through_gauge(const Tone& tone) {
  const std::complex<double> g = 1.0 / std::complex<double>(1.0, tone.frequency_hz / 5.0);
  return {tone.amplitude_m * std::abs(g), tone.frequency_hz, tone.phase + std::arg(g)};
}

PreprocessConfig fusion_config() {
  PreprocessConfig c;
  c.channels.displacement = true;
  c.channels.acceleration = true;
  c.channels.force = true;
  return c;
}

// Relative complex error of the fitted tone (amplitude and phase in one number).
double tone_error(const std::vector<double>& t, const std::vector<double>& y, const Tone& tone,
                  bool velocity, std::size_t from, std::size_t to,
                  const std::vector<double>& others) {
  const std::complex<double> got = fit_tone(t, y, tone.frequency_hz, from, to, others);
  const double amplitude = velocity ? tone.amplitude_m * tone.w() : tone.amplitude_m;
  // x = A sin(wt + p) = Re(A e^{j(wt + p - pi/2)}), x-dot = A w cos(wt + p) = Re(A w e^{j(wt + p)})
  const double phase = velocity ? tone.phase : tone.phase - kTwoPi / 4.0;
  return std::abs(got / std::polar(amplitude, phase) - 1.0);
}

TEST(MotionPaths, FusionIsAccurateAtTheRobotAndWheelFrequencies) {
  const std::size_t n = static_cast<std::size_t>(12.0 * kRate);
  const Tone gauge_robot = through_gauge(kRobot), gauge_wheel = through_gauge(kWheel),
             gauge_feed = through_gauge(kFeed);
  const auto out = test::run(fusion_config(), n, kRate, [&](RawSample& s) {
    const double t = s.time_s;
    // The gauge follows the slow feed and sees the vibration attenuated and late; the
    // accelerometer sees all of it. The fused x must be the true x.
    s.displacement_m = kDepth + gauge_feed.x(t) + gauge_robot.x(t) + gauge_wheel.x(t);
    s.acceleration_mps2 = kFeed.a(t) + kRobot.a(t) + kWheel.a(t);
    s.force_n = 10.0;
  });
  ASSERT_EQ(out.size(), n);
  const auto t = test::times(out);
  const auto x = test::positions(out);
  const auto v = test::velocities(out);
  // Away from the ends, where the kernels reach beyond the data (2.8 s at 512 Hz).
  const std::size_t from = 1500, to = n - 1500;
  double worst_x = 0.0, worst_v = 0.0;
  for (std::size_t i = from; i < to; ++i) {
    const double ti = t[i];
    // The slow feed comes from the gauge, so its lag at 0.3 Hz is in x: compare with what the
    // gauge says for it plus the true vibration.
    const double x_true = kDepth + gauge_feed.x(ti) + kRobot.x(ti) + kWheel.x(ti);
    const double v_true = gauge_feed.v(ti) + kRobot.v(ti) + kWheel.v(ti);
    worst_x = std::max(worst_x, std::abs(x[i] - x_true));
    worst_v = std::max(worst_v, std::abs(v[i] - v_true));
  }
  // 7 um of vibration: x within 1 nm, x-dot within 0.01 % of the wheel's 0.68 mm/s.
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_v, 1e-4 * kWheel.amplitude_m * kWheel.w());
  for (const Tone* tone : {&kRobot, &kWheel}) {
    const Tone& other = tone == &kRobot ? kWheel : kRobot;
    const std::vector<double> others{kFeed.frequency_hz, other.frequency_hz};
    const double ex = tone_error(t, x, *tone, false, from, to, others);
    const double ev = tone_error(t, v, *tone, true, from, to, others);
    EXPECT_LT(ex, 1e-4) << tone->frequency_hz << " Hz";
    EXPECT_LT(ev, 1e-4) << tone->frequency_hz << " Hz";
    std::cout << "fusion at " << tone->frequency_hz << " Hz: x error " << ex * 100.0
              << " %, x-dot error " << ev * 100.0 << " % (amplitude and phase)\n";
  }
}

// The reference the fusion is measured against: x-dot by the trapezoid rule on the same
// acceleration, at the same rate.
TEST(MotionPaths, TrapezoidReferenceLosesAmplitudeWhereTheFusionDoesNot) {
  const std::size_t n = static_cast<std::size_t>(12.0 * kRate);
  for (const Tone& tone : {kRobot, kWheel}) {
    PreprocessConfig c = fusion_config();
    const auto out = test::run(c, n, kRate, [&](RawSample& s) {
      s.displacement_m = kDepth;
      s.acceleration_mps2 = tone.a(s.time_s);
      s.force_n = 0.0;
    });
    const auto t = test::times(out);
    std::vector<double> trapezoid(n);
    trapezoid[0] = tone.v(0.0);
    for (std::size_t i = 1; i < n; ++i) {
      trapezoid[i] = trapezoid[i - 1] + 0.5 / kRate * (tone.a(t[i - 1]) + tone.a(t[i]));
    }
    const double peak = tone.amplitude_m * tone.w();
    const double ours =
        std::abs(fit_tone(t, test::velocities(out), tone.frequency_hz, 1500, n - 1500)) / peak;
    const double trap = std::abs(fit_tone(t, trapezoid, tone.frequency_hz, 1500, n - 1500)) / peak;
    std::cout << "x-dot amplitude at " << tone.frequency_hz << " Hz, 512 Hz: fusion "
              << (ours - 1.0) * 100.0 << " %, trapezoid " << (trap - 1.0) * 100.0 << " %\n";
    EXPECT_LT(std::abs(ours - 1.0), 1e-5);
    // The trapezoid's gain (wT/2) / tan(wT/2): -3.65 % at 53.75 Hz, -0.36 % at 17 Hz.
    const double half = 0.5 * tone.w() / kRate;
    EXPECT_NEAR(trap, half / std::tan(half), 1e-4);
  }
}

TEST(MotionPaths, AccelerationWithNominalDepth) {
  PreprocessConfig c;
  c.channels.acceleration = true;
  c.channels.force = true;
  c.nominal_depth_m = kDepth;
  const std::size_t n = static_cast<std::size_t>(12.0 * kRate);
  const auto out = test::run(c, n, kRate, [&](RawSample& s) {
    // A DC-coupled accelerometer: gravity's share along the normal is in the signal.
    s.acceleration_mps2 = 3.0 + kRobot.a(s.time_s) + kWheel.a(s.time_s);
    s.force_n = 10.0;
  });
  ASSERT_EQ(out.size(), n);
  double worst_x = 0.0, worst_v = 0.0;
  for (std::size_t i = 1500; i + 1500 < n; ++i) {
    const double t = out[i].time_s;
    worst_x =
        std::max(worst_x, std::abs(out[i].penetration_m - kDepth - kRobot.x(t) - kWheel.x(t)));
    worst_v = std::max(worst_v, std::abs(out[i].velocity_mps - kRobot.v(t) - kWheel.v(t)));
  }
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_v, 1e-4 * kWheel.amplitude_m * kWheel.w());
}

TEST(MotionPaths, DisplacementOnlyGivesItsFilteredDerivative) {
  PreprocessConfig c;
  c.channels.displacement = true;
  c.channels.force = true;
  const std::size_t n = static_cast<std::size_t>(6.0 * kRate);
  const auto out = test::run(c, n, kRate, [&](RawSample& s) {
    s.displacement_m = kDepth + kFeed.x(s.time_s) + kRobot.x(s.time_s);
    s.force_n = 10.0;
  });
  ASSERT_EQ(out.size(), n);
  double worst_x = 0.0, worst_v = 0.0;
  for (std::size_t i = 100; i + 100 < n; ++i) {
    const double t = out[i].time_s;
    worst_x = std::max(worst_x, std::abs(out[i].penetration_m - kDepth - kFeed.x(t) - kRobot.x(t)));
    worst_v = std::max(worst_v, std::abs(out[i].velocity_mps - kFeed.v(t) - kRobot.v(t)));
  }
  EXPECT_LT(worst_x, 1e-15);  // x is the gauge itself
  EXPECT_LT(worst_v, 1e-3 * kRobot.amplitude_m * kRobot.w());
}

TEST(MotionPaths, DecimationRejectsAnOutOfBandToneAndKeepsTheWheel) {
  // A 4096 Hz cell decimated to 512 Hz. A 500 Hz tool resonance (1 um) is beyond the
  // estimator's Nyquist; undecimated it would alias to 12 Hz, with the double integral's gain
  // (500/12)^2 on top. The anti-alias low-pass must leave only a trace of it.
  constexpr double kInput = 4096.0;
  const Tone resonance{1.0e-6, 500.0, 0.2};
  PreprocessConfig c = fusion_config();
  c.output_rate_hz = kRate;
  const std::size_t n = static_cast<std::size_t>(12.0 * kInput);
  const auto out = test::run(c, n, kInput, [&](RawSample& s) {
    const double t = s.time_s;
    s.displacement_m = kDepth;
    s.acceleration_mps2 = kWheel.a(t) + resonance.a(t);
    s.force_n = 10.0 + 5.0 * std::sin(kWheel.w() * t) + 5.0 * std::sin(resonance.w() * t);
  });
  ASSERT_EQ(out.size(), n / 8);
  for (std::size_t i = 1; i < out.size(); ++i) ASSERT_EQ(out[i].index, 8 * i);
  const auto t = test::times(out);
  const auto x = test::positions(out);
  const std::size_t from = 1500, to = out.size() - 1500;
  const double alias_hz = 512.0 - resonance.frequency_hz;
  const double ex = tone_error(t, x, kWheel, false, from, to, {alias_hz});
  const double ev = tone_error(t, test::velocities(out), kWheel, true, from, to, {alias_hz});
  const double alias_x = std::abs(fit_tone(t, x, alias_hz, from, to, {kWheel.frequency_hz}));
  const double alias_f =
      std::abs(fit_tone(t, test::forces(out), alias_hz, from, to, {kWheel.frequency_hz}));
  std::cout << "4096 -> 512 Hz: wheel x error " << ex * 100.0 << " %, x-dot " << ev * 100.0
            << " %; 500 Hz tone left at 12 Hz: x " << alias_x * 1e9 << " nm of 1000, F "
            << alias_f / 5.0 << " of the tone\n";
  EXPECT_LT(ex, 2e-4);
  EXPECT_LT(ev, 2e-4);
  EXPECT_LT(alias_x, 0.02 * resonance.amplitude_m);
  EXPECT_LT(alias_f, 1e-4 * 5.0);
}

}  // namespace
}  // namespace grindid::preprocess
