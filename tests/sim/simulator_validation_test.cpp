#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::sim {
namespace {

std::string rejection(const SimulationConfig& config) {
  try {
    GrindingSimulator simulator(config);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(SimulatorValidation, DefaultsAreValid) {
  EXPECT_EQ(rejection(SimulationConfig{}), "");
}

TEST(SimulatorValidation, MessagesStartWithTheField) {
  SimulationConfig config;
  config.levels[2].stiffness = -1.0;
  EXPECT_EQ(rejection(config).rfind("levels[2].stiffness:", 0), 0u) << rejection(config);

  config = SimulationConfig{};
  config.sample_rate_hz = 0.0;
  EXPECT_EQ(rejection(config).rfind("sample_rate_hz:", 0), 0u);

  config = SimulationConfig{};
  config.levels.clear();
  EXPECT_EQ(rejection(config).rfind("levels:", 0), 0u);

  config = SimulationConfig{};
  config.wheel_rpm = 60.0 * 300.0;  // above Nyquist at 512 Hz
  EXPECT_EQ(rejection(config).rfind("wheel_rpm:", 0), 0u);
}

TEST(SimulatorValidation, VibrationLargerThanPenetrationIsRejected) {
  SimulationConfig config;
  config.levels[0].target_force_n = 2.0;  // x0 = 0.12 mm, below the 0.7 mm vibration peak
  EXPECT_EQ(rejection(config).rfind("levels[0].target_force_n:", 0), 0u) << rejection(config);
}

}  // namespace
}  // namespace grindid::sim
