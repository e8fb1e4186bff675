// The flexible-manipulator mode: the robot's mode rings at its frequency with its damping,
// rises in contact, and force and motion come from one dynamics that obeys the contact law.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "grindid/sim/grinding_simulator.hpp"
#include "grindid/sim/tool_dynamics.hpp"
#include "sim_test_support.hpp"

namespace grindid::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

struct Ringing {
  double frequency_hz = 0.0;
  double damping_ratio = 0.0;
};

// Free decay of the tool about the rest position set by a constant command: frequency from the
// upward zero crossings of x - rest, damping from the logarithmic decrement of the peaks.
Ringing ring(const ToolDynamics& tool, const ContactLaw& law, double command, double rest,
             double kick) {
  const ToolDynamics::InputAt input = [command](double) { return ToolInput{command, 0.0, 0.0}; };
  ToolState state{rest + kick, 0.0};
  const double dt = 1.0e-5;
  std::vector<double> crossings;
  std::vector<double> peaks;
  double previous = state.x - rest;
  double before = 0.0;
  for (int i = 0; i < 200000; ++i) {
    state = tool.step(state, i * dt, dt, input, law);
    const double now = state.x - rest;
    if (previous < 0.0 && now >= 0.0) crossings.push_back((i + previous / (previous - now)) * dt);
    if (previous > before && previous > now && previous > 0.0) peaks.push_back(previous);
    before = previous;
    previous = now;
  }
  Ringing r;
  const std::size_t cycles = crossings.size() - 1;
  r.frequency_hz = static_cast<double>(cycles) / (crossings.back() - crossings.front());
  const double decrement = std::log(peaks[1] / peaks[6]) / 5.0;
  r.damping_ratio = decrement / std::sqrt(kTwoPi * kTwoPi + decrement * decrement);
  return r;
}

TEST(FlexibleManipulator, FreeModeRingsAtItsFrequencyWithItsDamping) {
  const ToolDynamics tool(10.0, 22.0, 0.05);
  EXPECT_NEAR(tool.stiffness_n_per_m(), 10.0 * std::pow(kTwoPi * 22.0, 2), 1e-6);
  const ContactLaw law{1.64e4, 222.2, 1.0};
  // In free air, 1 mm from the surface, kicked by 0.2 mm: never touches it.
  const Ringing r = ring(tool, law, -1.0e-3, -1.0e-3, 2.0e-4);
  EXPECT_NEAR(r.frequency_hz, 22.0 * std::sqrt(1.0 - 0.05 * 0.05), 0.01);
  EXPECT_NEAR(r.damping_ratio, 0.05, 0.001);
}

TEST(FlexibleManipulator, ContactStiffensTheMode) {
  const ToolDynamics tool(10.0, 22.0, 0.05);
  for (const double n : {1.0, 1.5}) {
    const ContactLaw law{n == 1.0 ? 1.64e4 : 5.0e5, 0.0, n};
    const double x0 = 1.2e-3;
    // The command that holds the tool at x0: k (u - x0) = h x0^n.
    const double command = x0 + law.force(x0, 0.0) / tool.stiffness_n_per_m();
    const Ringing r = ring(tool, law, command, x0, 1.0e-5);  // small: the linearised mode
    const double expected = tool.contact_mode_hz(law, x0);
    EXPECT_GT(expected, 22.5) << n;
    const double zeta =
        tool.damping_ns_per_m() /
        (2.0 * std::sqrt((tool.stiffness_n_per_m() + n * law.stiffness * std::pow(x0, n - 1.0)) *
                         tool.mass_kg()));
    EXPECT_NEAR(r.frequency_hz, expected * std::sqrt(1.0 - zeta * zeta), 0.002 * expected) << n;
  }
}

TEST(FlexibleManipulator, DynamicStiffnessPeaksAtTheContactMode) {
  const ToolDynamics tool(10.0, 22.0, 0.05);
  const ContactLaw law{1.64e4, 222.2, 1.0};
  const double x0 = 1.2e-3;
  const double w = kTwoPi * tool.contact_mode_hz(law, x0);
  // At resonance only the damping resists; away from it, stiffness or mass.
  EXPECT_LT(tool.dynamic_stiffness(w, law, x0), 0.5 * tool.dynamic_stiffness(0.5 * w, law, x0));
  EXPECT_LT(tool.dynamic_stiffness(w, law, x0), 0.5 * tool.dynamic_stiffness(2.0 * w, law, x0));
  EXPECT_NEAR(tool.dynamic_stiffness(0.0, law, x0), tool.stiffness_n_per_m() + law.stiffness, 1e-6);
}

SimulationConfig flexible(double exponent) {
  SimulationConfig config = test::noiseless(SimulationConfig{});
  config.flexible_manipulator = true;
  config.exponent = exponent;
  if (exponent != 1.0) config.levels = exponent_1_5_levels();
  return config;
}

TEST(FlexibleManipulator, ForceAndMotionSatisfyTheContactLaw) {
  for (const double n : {1.0, 1.5}) {
    const auto samples = test::run_all(flexible(n));
    std::size_t in_contact = 0;
    for (const SimSample& s : samples) {
      const double x = s.true_penetration_m;
      ASSERT_EQ(s.penetration_m, x);  // noiseless
      if (!s.in_contact) {
        ASSERT_EQ(s.force_n, 0.0) << s.time_s;
        continue;
      }
      ++in_contact;
      const double law = std::pow(x, n) * (s.true_stiffness + s.true_damping * s.true_velocity_mps);
      ASSERT_NEAR(s.force_n, law, 1e-12 * law) << s.time_s;
    }
    EXPECT_GT(in_contact, samples.size() / 2);
  }
}

TEST(FlexibleManipulator, VelocityIsTheDerivativeOfThePenetration) {
  SimulationConfig config = flexible(1.0);
  config.sample_rate_hz = 8192.0;
  config.contact_s = 2.0;
  config.levels.resize(1);
  const auto s = test::run_all(config);
  const double dt = 1.0 / config.sample_rate_hz;
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const double difference =
        (s[i + 1].true_penetration_m - s[i - 1].true_penetration_m) / (2 * dt);
    worst = std::max(worst, std::abs(difference - s[i].true_velocity_mps));
  }
  EXPECT_LT(worst, 1.0e-4);  // of ~0.1 m/s peaks: the central difference's own error
}

TEST(FlexibleManipulator, VibrationAsConfiguredAndOneContactPerPass) {
  for (const double n : {1.0, 1.5}) {
    const SimulationConfig config = flexible(n);
    const auto samples = test::run_all(config);
    // One contact per pass: the tool leaves the surface once.
    int contacts = 0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      if (samples[i].in_contact && !samples[i - 1].in_contact) ++contacts;
    }
    EXPECT_EQ(contacts, static_cast<int>(config.levels.size())) << n;
    // Steady contact of the first pass: x-dot rms of the prescribed mode's vibration (~5.5
    // cm/s), and the tool never loses contact.
    const double begin = config.approach_s + config.engagement_s + 1.0;
    const double end = begin + config.contact_s - 2.0;
    double sum = 0.0;
    double mean = 0.0;
    std::size_t count = 0;
    for (const SimSample& s : samples) {
      if (s.time_s < begin || s.time_s > end) continue;
      EXPECT_TRUE(s.in_contact) << s.time_s;
      sum += s.true_velocity_mps * s.true_velocity_mps;
      mean += s.true_force_n;
      ++count;
    }
    const double rms = std::sqrt(sum / static_cast<double>(count));
    EXPECT_GT(rms, 0.045) << n;
    EXPECT_LT(rms, 0.065) << n;
    // The mean force is the target: the command balances the contact quasi-statically.
    EXPECT_NEAR(mean / static_cast<double>(count), config.levels[0].target_force_n, 1.5) << n;
  }
}

TEST(FlexibleManipulator, InvalidSettingsAreRejected) {
  SimulationConfig config;
  config.flexible_manipulator = true;
  config.tool_mass_kg = 0.0;
  EXPECT_THROW(GrindingSimulator{config}, std::invalid_argument);
  config = SimulationConfig{};
  config.flexible_manipulator = true;
  config.robot_damping_ratio = 1.0;
  EXPECT_THROW(GrindingSimulator{config}, std::invalid_argument);
}

}  // namespace
}  // namespace grindid::sim
