// The simulator's output has the statistics its configuration asks for.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "grindid/sim/grinding_simulator.hpp"
#include "sim_test_support.hpp"

namespace grindid::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

struct ContactRun {
  std::size_t begin = 0;
  std::size_t end = 0;  // one past the last
};

std::vector<ContactRun> contact_runs(const std::vector<SimSample>& samples) {
  std::vector<ContactRun> runs;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!samples[i].in_contact) continue;
    if (runs.empty() || runs.back().end != i) runs.push_back({i, i});
    runs.back().end = i + 1;
  }
  return runs;
}

// Samples of the steady contact phase of pass `level` (no ramps).
std::vector<SimSample> steady_contact(const std::vector<SimSample>& samples,
                                      const SimulationConfig& c, std::size_t level) {
  const double pass = c.approach_s + c.engagement_s + c.contact_s + c.disengagement_s + c.gap_s;
  const double begin = level * pass + c.approach_s + c.engagement_s;
  std::vector<SimSample> out;
  for (const auto& s : samples) {
    if (s.time_s >= begin && s.time_s < begin + c.contact_s) out.push_back(s);
  }
  return out;
}

// Amplitude of the tone at frequency_hz in the penetration signal (mean removed).
double tone_amplitude(const std::vector<SimSample>& samples, double frequency_hz) {
  double mean = 0.0;
  for (const auto& s : samples) mean += s.penetration_m;
  mean /= samples.size();
  std::complex<double> sum = 0.0;
  for (const auto& s : samples) {
    sum += (s.penetration_m - mean) * std::polar(1.0, -kTwoPi * frequency_hz * s.time_s);
  }
  return 2.0 * std::abs(sum) / samples.size();
}

double standard_deviation(const std::vector<double>& values) {
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= values.size();
  double sum = 0.0;
  for (double v : values) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / (values.size() - 1));
}

TEST(SimulatorStatistics, OneContactSegmentPerLevelWithItsTruth) {
  const SimulationConfig config;
  const auto samples = test::run_all(config);
  const auto runs = contact_runs(samples);
  ASSERT_EQ(runs.size(), config.levels.size());
  const double expected_len =
      (config.engagement_s + config.contact_s + config.disengagement_s) * config.sample_rate_hz;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_NEAR(static_cast<double>(runs[i].end - runs[i].begin), expected_len, 2.0);
    for (std::size_t k = runs[i].begin; k < runs[i].end; ++k) {
      ASSERT_EQ(samples[k].segment, static_cast<int>(i));
      ASSERT_EQ(samples[k].power_w, config.levels[i].power_w);
      ASSERT_EQ(samples[k].true_stiffness, config.levels[i].stiffness);
      ASSERT_EQ(samples[k].true_damping, config.levels[i].damping);
      ASSERT_EQ(samples[k].true_exponent, config.exponent);
    }
  }
  for (const auto& s : samples) {
    if (!s.in_contact) {
      ASSERT_EQ(s.segment, -1);
    }
  }
}

TEST(SimulatorStatistics, SampleTimesFollowTheRate) {
  SimulationConfig config;
  config.sample_rate_hz = 1000.0;
  config.contact_s = 1.0;
  const auto samples = test::run_all(config);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ASSERT_EQ(samples[i].seq, i);
    ASSERT_DOUBLE_EQ(samples[i].time_s, i / 1000.0);
  }
}

TEST(SimulatorStatistics, ForceNoiseOutsideContactHasConfiguredSd) {
  SimulationConfig config;
  config.force_noise_sd_n = 0.05;
  const auto samples = test::run_all(config);
  std::vector<double> free_air;
  for (const auto& s : samples) {
    if (!s.in_contact) free_air.push_back(s.force_n);
  }
  ASSERT_GT(free_air.size(), 4000u);
  EXPECT_NEAR(standard_deviation(free_air), 0.05, 0.05 * 0.05);
}

TEST(SimulatorStatistics, PenetrationAndVelocityNoiseHaveConfiguredSd) {
  SimulationConfig config;
  config.wheel_amplitude_m = 0.0;
  config.robot_mode_amplitude_m = 0.0;
  config.depth_variation = 0.0;
  config.penetration_noise_sd_m = 2e-6;
  config.velocity_noise_sd_mps = 1e-3;
  const auto samples = test::run_all(config);
  const auto steady = steady_contact(samples, config, 2);
  std::vector<double> x, v;
  for (const auto& s : steady) {
    x.push_back(s.penetration_m);
    v.push_back(s.velocity_mps);
  }
  EXPECT_NEAR(standard_deviation(x), 2e-6, 2e-6 * 0.05);
  EXPECT_NEAR(standard_deviation(v), 1e-3, 1e-3 * 0.05);
}

TEST(SimulatorStatistics, MeanContactForceMatchesTargetForBothExponents) {
  for (double n : {1.0, 1.5}) {
    SimulationConfig config;
    config.exponent = n;
    const auto samples = test::run_all(config);
    for (std::size_t level = 0; level < config.levels.size(); ++level) {
      double mean = 0.0;
      const auto steady = steady_contact(samples, config, level);
      for (const auto& s : steady) mean += s.force_n;
      mean /= steady.size();
      EXPECT_NEAR(mean, config.levels[level].target_force_n,
                  0.005 * config.levels[level].target_force_n)
          << "n=" << n << " level " << level;
    }
  }
}

TEST(SimulatorStatistics, VibrationTonesHaveConfiguredFrequencyAndAmplitude) {
  const SimulationConfig config = test::noiseless(SimulationConfig{});
  const auto samples = test::run_all(config);
  const auto steady = steady_contact(samples, config, 0);
  EXPECT_NEAR(tone_amplitude(steady, config.wheel_rpm / 60.0), config.wheel_amplitude_m,
              0.03 * config.wheel_amplitude_m);
  EXPECT_NEAR(tone_amplitude(steady, config.robot_mode_hz), config.robot_mode_amplitude_m,
              0.05 * config.robot_mode_amplitude_m);
  // Off the tones there is nothing.
  EXPECT_LT(tone_amplitude(steady, 100.0), 0.02 * config.wheel_amplitude_m);
}

TEST(SimulatorStatistics, ForceFollowsHuntCrossleyAndVelocityIsTheDerivative) {
  SimulationConfig config = test::noiseless(SimulationConfig{});
  config.exponent = 1.5;
  config.contact_s = 2.0;
  const auto samples = test::run_all(config);
  std::size_t checked = 0;
  for (std::size_t i = 1; i + 1 < samples.size(); ++i) {
    const SimSample& s = samples[i];
    if (!s.in_contact) continue;
    const double model =
        s.true_stiffness * std::pow(s.penetration_m, s.true_exponent) +
        s.true_damping * std::pow(s.penetration_m, s.true_exponent) * s.velocity_mps;
    ASSERT_NEAR(s.force_n, model, 1e-9 * std::abs(model)) << "sample " << i;
    // Central difference vs the analytic derivative: error ~ (w dt)^2 / 6 of the amplitude.
    const double dt = samples[i + 1].time_s - samples[i - 1].time_s;
    const double numeric = (samples[i + 1].penetration_m - samples[i - 1].penetration_m) / dt;
    ASSERT_NEAR(numeric, s.velocity_mps, 0.1 * 0.05) << "sample " << i;
    ++checked;
  }
  EXPECT_GT(checked, 5000u);
}

// The design rule: over one pass the damping must be identifiable to a few percent,
// sd(b)/b ~ sigma_F / (b * rms(x^n x-dot) * sqrt(N)).
TEST(SimulatorStatistics, DampingIsIdentifiableToAFewPercentPerPass) {
  for (double n : {1.0, 1.5}) {
    SimulationConfig config;
    config.exponent = n;
    const auto samples = test::run_all(config);
    for (const ContactRun& run : contact_runs(samples)) {
      double sum_sq = 0.0;
      double xdot_sq = 0.0;
      for (std::size_t k = run.begin; k < run.end; ++k) {
        if (samples[k].penetration_m <= 0.0) continue;  // noise at the very edge of contact
        const double regressor = std::pow(samples[k].penetration_m, n) * samples[k].velocity_mps;
        sum_sq += regressor * regressor;
        xdot_sq += samples[k].velocity_mps * samples[k].velocity_mps;
      }
      const double count = static_cast<double>(run.end - run.begin);
      const double xdot_rms = std::sqrt(xdot_sq / count);
      EXPECT_GT(xdot_rms, 0.02);
      EXPECT_LT(xdot_rms, 0.08);
      const double relative_sd =
          config.force_noise_sd_n / (samples[run.begin].true_damping * std::sqrt(sum_sq));
      EXPECT_LT(relative_sd, 0.04) << "n=" << n << " segment " << samples[run.begin].segment;
    }
  }
}

}  // namespace
}  // namespace grindid::sim
