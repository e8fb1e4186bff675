// The simulator's raw sensor channels: what each measures, in which unit, with which lag and
// offset, and that adding them leaves the clean channels as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "grindid/sim/grinding_simulator.hpp"
#include "grindid/sim/simulation_csv.hpp"
#include "sim_test_support.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::sim {
namespace {

constexpr double kG = 9.80665;
constexpr double kTwoPi = 6.283185307179586;

SimulationConfig quiet_raw(SimulationConfig config) {
  config = test::noiseless(config);
  config.acceleration_noise_sd_g = 0.0;
  config.gauge_noise_sd_m = 0.0;
  return config;
}

SimulationConfig short_run() {
  SimulationConfig config;
  config.contact_s = 2.0;
  config.levels.resize(2);
  return config;
}

double dot(const Vector3& a, const Vector3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

std::vector<double> split(const std::string& line) {
  std::vector<double> values;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) values.push_back(std::stod(field));
  return values;
}

TEST(RawChannels, CsvColumnsAreInGMicrometresAndNewtons) {
  const SimulationConfig config = short_run();
  const grindid::test::ScratchDir scratch("raw-units");
  const auto path = scratch.path() / "raw.csv";
  const std::size_t rows = write_simulation_csv(config, path.string(), SimulationCsvFormat::kRaw);
  const auto samples = test::run_all(config);
  ASSERT_EQ(rows, samples.size());

  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,ax_g,ay_g,az_g,gauge_um,Fx_N,Fy_N,Fz_N,P_W,h_true,b_true,n_true");
  for (std::size_t i = 0; std::getline(in, line); ++i) {
    const auto v = split(line);
    ASSERT_EQ(v.size(), 12u) << line;
    const SimSample& s = samples[i];
    EXPECT_DOUBLE_EQ(v[0], s.time_s);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(v[1 + a] * kG, s.raw.acceleration_mps2[a], 1e-8 * (1.0 + std::abs(v[1 + a])));
      EXPECT_NEAR(v[5 + a], s.raw.force_n[a], 1e-8 * (1.0 + std::abs(v[5 + a])));
    }
    EXPECT_NEAR(v[4] * 1.0e-6, s.raw.gauge_m, 1e-12 * (1.0 + std::abs(v[4])));
    EXPECT_EQ(v[8], s.power_w);
    EXPECT_EQ(v[9], s.true_stiffness);
  }
}

TEST(RawChannels, CleanChannelsDoNotDependOnTheRawSensors) {
  SimulationConfig plain = short_run();
  SimulationConfig other = plain;
  other.acceleration_noise_sd_g = 0.05;
  other.gauge_bandwidth_hz = 1.0;
  other.force_offset_n = -7.0;
  other.sensor_normal = {1.0, 2.0, 3.0};
  const auto a = test::run_all(plain);
  const auto b = test::run_all(other);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].penetration_m, b[i].penetration_m) << i;
    ASSERT_EQ(a[i].velocity_mps, b[i].velocity_mps) << i;
    ASSERT_EQ(a[i].force_n, b[i].force_n) << i;
  }
}

// x'' from the sampled truth at a rate where the second difference is accurate (the wheel tone
// at 8192 Hz: 0.01 % gain error), for both ways of making the motion.
void expect_acceleration_is_second_derivative(bool flexible) {
  SimulationConfig config = quiet_raw(short_run());
  config.sample_rate_hz = 8192.0;
  config.flexible_manipulator = flexible;
  config.transverse_amplitude_m = 0.0;
  const auto s = test::run_all(config);
  const double dt = 1.0 / config.sample_rate_hz;
  double worst = 0.0;
  double peak = 0.0;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    if (!s[i].in_contact || !s[i - 1].in_contact || !s[i + 1].in_contact) continue;
    const double second_difference = (s[i + 1].true_penetration_m - 2.0 * s[i].true_penetration_m +
                                      s[i - 1].true_penetration_m) /
                                     (dt * dt);
    const double measured = s[i].raw.acceleration_mps2[2];
    worst = std::max(worst, std::abs(measured - second_difference));
    peak = std::max(peak, std::abs(measured));
  }
  EXPECT_GT(peak, 5.0);  // the contact vibration: about 1 g
  EXPECT_LT(worst, 0.002 * peak) << "flexible " << flexible;
}

TEST(RawChannels, NormalAccelerationIsTheSecondDerivativeOfThePenetration) {
  expect_acceleration_is_second_derivative(false);
  expect_acceleration_is_second_derivative(true);
}

TEST(RawChannels, VectorChannelsProjectOntoTheNormal) {
  SimulationConfig config = quiet_raw(short_run());
  config.sensor_normal = {0.0, 0.6, 0.8};
  GrindingSimulator simulator(config);
  const RawSensorModel geometry(config);
  const Vector3& n = geometry.normal();
  const Vector3& feed = geometry.feed_direction();
  EXPECT_NEAR(dot(n, n), 1.0, 1e-12);
  EXPECT_NEAR(dot(n, feed), 0.0, 1e-12);
  const double w = kTwoPi * config.wheel_rpm / 60.0;
  const double transverse = w * w * config.transverse_amplitude_m;
  while (const auto s = simulator.next()) {
    const Vector3& a = s->raw.acceleration_mps2;
    EXPECT_NEAR(dot(a, n), s->true_acceleration_mps2, 1e-9);
    // What is left is the imbalance's circle, in the plane normal to the contact.
    const Vector3 rest{a[0] - n[0] * dot(a, n), a[1] - n[1] * dot(a, n), a[2] - n[2] * dot(a, n)};
    EXPECT_NEAR(std::sqrt(dot(rest, rest)), transverse, 1e-9 * transverse);
    const Vector3 offsets = geometry.force_offsets(s->time_s);
    EXPECT_NEAR(dot(s->raw.force_n, n), s->true_force_n + dot(offsets, n), 1e-9);
    EXPECT_NEAR(s->raw.force_offset_n, dot(offsets, n), 1e-12);
    // The grinding force acts along the feed direction.
    EXPECT_NEAR(dot(s->raw.force_n, feed) - dot(offsets, feed),
                config.tangential_force_ratio * s->true_force_n, 1e-9);
  }
}

TEST(RawChannels, GaugeIsAFirstOrderLagOfThePenetration) {
  SimulationConfig config = quiet_raw(short_run());
  config.sample_rate_hz = 4096.0;
  const auto s = test::run_all(config);
  const double tau = 1.0 / (kTwoPi * config.gauge_bandwidth_hz);
  const double dt = 1.0 / config.sample_rate_hz;
  double residual = 0.0;
  double lag = 0.0;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const double g = s[i].raw.gauge_m;
    const double rate = (s[i + 1].raw.gauge_m - s[i - 1].raw.gauge_m) / (2.0 * dt);
    // tau g' + g = x, up to the central difference's error on g (smooth: the lag filters it).
    residual = std::max(residual, std::abs(tau * rate + g - s[i].true_penetration_m));
    lag = std::max(lag, std::abs(g - s[i].true_penetration_m));
  }
  EXPECT_LT(residual, 2.0e-6);
  // ... and it does lag: the 22 and 54 Hz vibration is nearly gone from it.
  EXPECT_GT(lag, 4.0e-4);
  // At rest it reads the penetration (the first sample: the tool in free air).
  EXPECT_DOUBLE_EQ(s.front().raw.gauge_m, s.front().true_penetration_m);
}

TEST(RawChannels, GaugeIsInMicrometresWithItsNoise) {
  SimulationConfig config = short_run();
  config.gauge_noise_sd_m = 2.0e-6;
  SimulationConfig quiet = config;
  quiet.gauge_noise_sd_m = 0.0;
  const auto noisy = test::run_all(config);
  const auto clean = test::run_all(quiet);
  double sum = 0.0;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    const double d = noisy[i].raw.gauge_m - clean[i].raw.gauge_m;
    sum += d * d;
  }
  EXPECT_NEAR(std::sqrt(sum / static_cast<double>(noisy.size())), 2.0e-6, 0.1e-6);
}

TEST(RawChannels, ForceOffsetDriftsSlowly) {
  SimulationConfig config = quiet_raw(SimulationConfig{});
  const auto s = test::run_all(config);
  const RawSensorModel geometry(config);
  // Along the (default z) normal: the force plus the offset of the z axis.
  for (const SimSample& sample : s) {
    ASSERT_NEAR(sample.raw.force_n[2] - sample.true_force_n, sample.raw.force_offset_n, 1e-9);
  }
  const double start = s.front().raw.force_offset_n;
  const double end = s.back().raw.force_offset_n;
  const double duration = s.back().time_s - s.front().time_s;
  // A few N, drifting by about force_drift_n_per_s * duration over the run ...
  EXPECT_GT(std::abs(start), 2.0);
  EXPECT_NEAR(end - start, config.force_drift_n_per_s * duration, 2.0 * config.force_wander_n);
  EXPECT_GT(end - start, 0.5);
  // ... and slowly: never more than drift + wander rate per second.
  const double max_rate =
      config.force_drift_n_per_s + config.force_wander_n * kTwoPi / config.force_wander_period_s;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double rate =
        (s[i].raw.force_offset_n - s[i - 1].raw.force_offset_n) / (s[i].time_s - s[i - 1].time_s);
    ASSERT_LE(std::abs(rate), 1.01 * max_rate) << s[i].time_s;
  }
  // Each axis has its own offset.
  const Vector3 o = geometry.force_offsets(10.0);
  EXPECT_NE(o[0], o[1]);
  EXPECT_NE(o[1], o[2]);
}

TEST(RawChannels, LeadInHoldsTheToolAtRestInFreeAir) {
  for (const bool flexible : {false, true}) {
    SimulationConfig config = quiet_raw(short_run());
    config.flexible_manipulator = flexible;
    const std::uint64_t plain = GrindingSimulator(config).total_samples();
    config.lead_in_s = 2.0;
    const auto s = test::run_all(config);
    ASSERT_EQ(s.size(), plain + 1024u);
    for (std::size_t i = 0; i < 1024; ++i) {
      ASSERT_NEAR(s[i].true_penetration_m, -config.clearance_m, 1e-12) << i;
      ASSERT_NEAR(s[i].true_acceleration_mps2, 0.0, 1e-9) << i;
      ASSERT_FALSE(s[i].in_contact);
    }
    // The first pass still has its contact, after the lead-in.
    const auto first =
        std::find_if(s.begin(), s.end(), [](const SimSample& x) { return x.in_contact; });
    ASSERT_NE(first, s.end());
    EXPECT_NEAR(first->time_s, config.lead_in_s + config.approach_s, 0.01) << flexible;
  }
}

TEST(RawChannels, InvalidSensorSettingsAreRejected) {
  SimulationConfig config;
  config.sensor_normal = {0.0, 0.0, 0.0};
  EXPECT_THROW(GrindingSimulator{config}, std::invalid_argument);
  config = SimulationConfig{};
  config.gauge_bandwidth_hz = 0.0;
  EXPECT_THROW(GrindingSimulator{config}, std::invalid_argument);
  config = SimulationConfig{};
  config.force_wander_period_s = -1.0;
  EXPECT_THROW(GrindingSimulator{config}, std::invalid_argument);
  config = SimulationConfig{};
  config.lead_in_s = -1.0;
  EXPECT_THROW(GrindingSimulator{config}, std::invalid_argument);
}

}  // namespace
}  // namespace grindid::sim
