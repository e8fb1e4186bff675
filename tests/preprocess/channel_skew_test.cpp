// Timing between the force and the motion channels: whatever filtering a path applies (fusion
// kernels, differentiator, anti-alias low-pass, delay_s advance), force and motion must leave
// the preprocessing describing the same instant. Measured by fitting the phase of the same
// tones through both paths: skew = (phase of x - phase of F) / w, < 0.1 us at 17-60 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <string>

#include "preprocess_test_support.hpp"

namespace grindid::preprocess {
namespace {

using test::fit_tone;
using test::kTwoPi;

const std::vector<double> kTones{17.0, 30.0, 53.75, 60.0};

// Known sensor delays of a cell (what delay_s describes): each sample at t reports the process
// at t - delay.
struct SensorDelays {
  double force_s = 0.0, acceleration_s = 0.0, displacement_s = 0.0, penetration_s = 0.0;
};

struct Skew {
  double worst_x_us = 0.0;  // x against F
  double worst_v_us = 0.0;  // x-dot against F (which leads x by a quarter period)
};

// x = depth + sum of tones, F = 20 N + k * (x - depth): F and x in phase by construction.
Skew measure(PreprocessConfig c, double rate_hz, const SensorDelays& d) {
  const double depth = 1.0e-3, amplitude = 2.0e-6, stiffness = 4.0e6;
  const auto vibration = [&](double t) {
    double x = 0.0;
    for (double f : kTones) x += amplitude * std::sin(kTwoPi * f * t + f * 0.01);
    return x;
  };
  const auto acceleration = [&](double t) {
    double a = 0.0;
    for (double f : kTones) {
      const double w = kTwoPi * f;
      a -= w * w * amplitude * std::sin(w * t + f * 0.01);
    }
    return a;
  };
  const auto velocity = [&](double t) {
    double v = 0.0;
    for (double f : kTones) {
      const double w = kTwoPi * f;
      v += w * amplitude * std::cos(w * t + f * 0.01);
    }
    return v;
  };
  const std::size_t n = static_cast<std::size_t>(10.0 * rate_hz);
  const auto out = test::run(c, n, rate_hz, [&](RawSample& s) {
    const double t = s.time_s;
    s.force_n = 20.0 + stiffness * vibration(t - d.force_s);
    s.acceleration_mps2 = acceleration(t - d.acceleration_s);
    s.displacement_m = depth + vibration(t - d.displacement_s);
    s.penetration_m = depth + vibration(t - d.penetration_s);
    s.velocity_mps = velocity(t - d.penetration_s);
  });
  const auto t = test::times(out);
  const auto x = test::positions(out);
  const auto v = test::velocities(out);
  const auto f = test::forces(out);
  // Skip the ends, where the kernels reach beyond the data.
  const std::size_t margin = std::min<std::size_t>(out.size() / 3, 1500);
  Skew skew;
  for (std::size_t k = 0; k < kTones.size(); ++k) {
    std::vector<double> others;
    for (std::size_t o = 0; o < kTones.size(); ++o) {
      if (o != k) others.push_back(kTones[o]);
    }
    const std::size_t to = out.size() - margin;
    const auto px = fit_tone(t, x, kTones[k], margin, to, others);
    const auto pv = fit_tone(t, v, kTones[k], margin, to, others);
    const auto pf = fit_tone(t, f, kTones[k], margin, to, others);
    const double w = kTwoPi * kTones[k];
    const double sx = std::arg(px / pf) / w * 1e6;
    const double sv = std::arg(pv / (pf * std::complex<double>(0.0, 1.0))) / w * 1e6;
    skew.worst_x_us = std::max(skew.worst_x_us, std::abs(sx));
    skew.worst_v_us = std::max(skew.worst_v_us, std::abs(sv));
  }
  return skew;
}

PreprocessConfig fusion() {
  PreprocessConfig c;
  c.channels.acceleration = c.channels.displacement = c.channels.force = true;
  return c;
}
PreprocessConfig penetration(bool with_velocity) {
  PreprocessConfig c;
  c.channels.penetration = c.channels.force = true;
  c.channels.velocity = with_velocity;
  return c;
}
PreprocessConfig with_delays(PreprocessConfig c, const SensorDelays& d) {
  c.delays.force_s = d.force_s;
  c.delays.acceleration_s = d.acceleration_s;
  c.delays.displacement_s = d.displacement_s;
  c.delays.penetration_s = c.delays.velocity_s = d.penetration_s;
  return c;
}
PreprocessConfig decimating(PreprocessConfig c) {
  c.output_rate_hz = 512.0;
  return c;
}

// A charge amplifier's 1.3 ms, the accelerometer's 0.25 ms, a gauge's 20 ms, a position
// interface's 3.1 ms: fractional samples at both rates.
const SensorDelays kCell{1.3e-3, 0.25e-3, 20e-3, 3.1e-3};

void expect_aligned(const std::string& what, const PreprocessConfig& c, double rate_hz,
                    const SensorDelays& d) {
  const Skew s = measure(c, rate_hz, d);
  std::cout << what << ": skew x " << s.worst_x_us << " us, x-dot " << s.worst_v_us << " us\n";
  EXPECT_LT(s.worst_x_us, 0.1) << what;
  EXPECT_LT(s.worst_v_us, 0.1) << what;
}

TEST(ChannelSkew, FusionWithoutDelays) {
  expect_aligned("fusion 512 Hz", fusion(), 512.0, {});
}
TEST(ChannelSkew, FusionWithCompensatedDelays) {
  expect_aligned("fusion 512 Hz, delay_s", with_delays(fusion(), kCell), 512.0, kCell);
}
TEST(ChannelSkew, FusionDecimatedWithCompensatedDelays) {
  expect_aligned("fusion 4096 -> 512 Hz", decimating(fusion()), 4096.0, {});
  expect_aligned("fusion 4096 -> 512 Hz, delay_s", decimating(with_delays(fusion(), kCell)), 4096.0,
                 kCell);
}
TEST(ChannelSkew, PenetrationPaths) {
  expect_aligned("penetration + velocity, delay_s", with_delays(penetration(true), kCell), 512.0,
                 kCell);
  expect_aligned("penetration only (differentiated), delay_s",
                 with_delays(penetration(false), kCell), 512.0, kCell);
  expect_aligned("penetration + velocity 2048 -> 512 Hz, delay_s",
                 decimating(with_delays(penetration(true), kCell)), 2048.0, kCell);
}

TEST(ChannelSkew, UncompensatedDelaysShowUpAsSkew) {
  // The measurement can see a skew: the same cell without delay_s is off by the force's lag
  // behind the accelerometer (the gauge only carries the low band).
  const Skew s = measure(fusion(), 512.0, kCell);
  EXPECT_NEAR(s.worst_x_us, (kCell.force_s - kCell.acceleration_s) * 1e6, 1.0);
}

TEST(ChannelSkew, LookAheadItAdds) {
  struct Case {
    std::string name;
    PreprocessConfig config;
    double rate_hz;
  };
  const std::vector<Case> cases{
      {"penetration + velocity, 512 Hz", penetration(true), 512.0},
      {"penetration only, 512 Hz", penetration(false), 512.0},
      {"displacement only, 512 Hz",
       [] {
         PreprocessConfig c;
         c.channels.displacement = c.channels.force = true;
         return c;
       }(),
       512.0},
      {"fusion, 512 Hz", fusion(), 512.0},
      {"fusion, 512 Hz, delay_s", with_delays(fusion(), kCell), 512.0},
      {"penetration + velocity, 4096 -> 512 Hz", decimating(penetration(true)), 4096.0},
      {"penetration only, 4096 -> 512 Hz", decimating(penetration(false)), 4096.0},
      {"fusion, 4096 -> 512 Hz", decimating(fusion()), 4096.0},
  };
  for (const Case& k : cases) {
    Preprocessor p(k.config);
    for (int i = 0; i < 64; ++i) {
      RawSample s;
      s.time_s = i / k.rate_hz;
      s.penetration_m = s.displacement_m = 1e-3;
      s.velocity_mps = s.acceleration_mps2 = 0.0;
      s.force_n = 1.0;
      p.push(s);
    }
    ASSERT_TRUE(p.designed());
    std::cout << "look-ahead " << k.name << ": " << p.look_ahead_input_samples()
              << " input samples = " << p.look_ahead_s() * 1e3 << " ms\n";
    // Every sample but the last look-ahead ones is out once enough later ones are in.
    std::size_t popped = 0;
    while (p.pop()) ++popped;
    const std::size_t step = p.decimation();
    const std::size_t pushed = 64;
    if (p.look_ahead_input_samples() < pushed) {
      EXPECT_EQ(popped, (pushed - p.look_ahead_input_samples() + step - 1) / step) << k.name;
    } else {
      EXPECT_EQ(popped, 0u) << k.name;
    }
  }
}

}  // namespace
}  // namespace grindid::preprocess
