// Decimation of a faster sensor to output_rate_hz: the linear-phase anti-alias low-pass keeps
// the estimator's band and removes what would fold into it.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "preprocess_test_support.hpp"

namespace grindid::preprocess {
namespace {

using test::fit_tone;
using test::kTwoPi;

constexpr double kOutput = 512.0;

PreprocessConfig decimating_force_and_motion() {
  PreprocessConfig c;
  c.channels.penetration = c.channels.velocity = c.channels.force = true;
  c.output_rate_hz = kOutput;
  return c;
}

// Gain of a force tone of frequency_hz at input_hz, read at the frequency it appears at in the
// output (itself below 256 Hz, its alias above).
double gain(double input_hz, double frequency_hz) {
  const double folded = std::abs(frequency_hz - kOutput * std::round(frequency_hz / kOutput));
  const std::size_t n = static_cast<std::size_t>(4.0 * input_hz);
  const auto out = test::run(decimating_force_and_motion(), n, input_hz, [&](RawSample& s) {
    s.penetration_m = 1e-3;
    s.velocity_mps = 0.0;
    s.force_n = 10.0 + std::sin(kTwoPi * frequency_hz * s.time_s + 0.7);
  });
  EXPECT_EQ(out.size(), n / static_cast<std::size_t>(input_hz / kOutput));
  const std::size_t margin = 200;
  return std::abs(
      fit_tone(test::times(out), test::forces(out), folded, margin, out.size() - margin));
}

TEST(Decimation, PassbandIsFlatAndTheFoldingBandIsRemoved) {
  for (double input : {1024.0, 4096.0, 7168.0}) {
    for (double f : {5.0, 17.0, 53.75, 100.0, 150.0}) {
      const double g = gain(input, f);
      EXPECT_NEAR(g, 1.0, 2e-4) << input << " Hz input, " << f << " Hz";
    }
    // Everything that folds into 0..256 Hz from 256 Hz up to the input's Nyquist.
    for (double f = 262.0; f<0.5 * input; f += 0.5 * input> 1024.0 ? 131.0 : 43.0) {
      const double g = gain(input, f);
      EXPECT_LT(g, 2e-4) << input << " Hz input, " << f << " Hz (-74 dB)";
    }
    std::cout << input << " -> 512 Hz: 53.75 Hz gain " << gain(input, 53.75) << ", 500 Hz "
              << 20.0 * std::log10(gain(input, 500.0)) << " dB\n";
  }
}

TEST(Decimation, OutputIsEveryNthSampleAtItsOwnTime) {
  PreprocessConfig c = decimating_force_and_motion();
  const auto out = test::run(c, 4096, 4096.0, [](RawSample& s) {
    s.penetration_m = 1e-3 + s.time_s;
    s.velocity_mps = 1.0;
    s.force_n = 3.0;
  });
  ASSERT_EQ(out.size(), 512u);
  for (std::size_t i = 0; i < out.size(); ++i) {
    ASSERT_EQ(out[i].index, 8 * i);
    ASSERT_DOUBLE_EQ(out[i].time_s, 8.0 * static_cast<double>(i) / 4096.0);
    if (i > 20 && i + 20 < out.size()) {
      // A ramp passes a symmetric unit-gain low-pass unchanged.
      ASSERT_NEAR(out[i].penetration_m, 1e-3 + out[i].time_s, 1e-12);
    }
  }
}

TEST(Decimation, RateThatIsNoMultipleIsAnError) {
  PreprocessConfig c = decimating_force_and_motion();
  Preprocessor p(c);
  try {
    for (int i = 0; i < 64; ++i) {
      RawSample s;
      s.time_s = i / 1000.0;
      s.penetration_m = 1e-3;
      s.velocity_mps = 0.0;
      s.force_n = 0.0;
      p.push(s);
    }
    FAIL() << "1000 Hz into 512 Hz accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not an integer multiple of output_rate_hz"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace grindid::preprocess
