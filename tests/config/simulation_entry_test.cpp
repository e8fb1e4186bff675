#include "grindid/config/simulation_entry.hpp"

#include <gtest/gtest.h>

#include "config_test_support.hpp"

namespace grindid::config {
namespace {

using test::error_of;

sim::SimulationConfig parse(const std::string& yaml) {
  const YamlDocument doc = YamlDocument::parse(yaml, "sim.yaml");
  MappingReader root(doc, doc.root(), "");
  auto config = parse_simulation(root.child("simulation"));
  root.reject_unknown_keys();
  return config;
}

std::string error(const std::string& yaml) {
  return error_of(yaml,
                  [](const MappingReader& root) { parse_simulation(root.child("simulation")); });
}

TEST(SimulationEntry, EmptyMappingGivesDefaults) {
  const auto c = parse("simulation: {}\n");
  EXPECT_EQ(c.levels.size(), 5u);
  EXPECT_DOUBLE_EQ(c.exponent, 1.0);
  EXPECT_DOUBLE_EQ(c.sample_rate_hz, 512.0);
  EXPECT_EQ(c.seed, 1u);
}

TEST(SimulationEntry, OverridesAndLevels) {
  const auto c = parse(
      "simulation:\n"
      "  exponent: 1.5\n"
      "  contact_s: 4\n"
      "  seed: 99\n"
      "  force_noise_sd_n: 0.05\n"
      "  levels:\n"
      "    - {power_w: 100, stiffness: 1.0e4, damping: 100, target_force_n: 25}\n");
  EXPECT_DOUBLE_EQ(c.exponent, 1.5);
  EXPECT_DOUBLE_EQ(c.contact_s, 4.0);
  EXPECT_EQ(c.seed, 99u);
  EXPECT_DOUBLE_EQ(c.force_noise_sd_n, 0.05);
  ASSERT_EQ(c.levels.size(), 1u);
  EXPECT_DOUBLE_EQ(c.levels[0].target_force_n, 25.0);
}

TEST(SimulationEntry, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(
      error("simulation:\n  contact: 4\n").rfind("test.yaml:2: simulation.contact: unknown key", 0),
      0u);
  EXPECT_EQ(error("simulation:\n  seed: 1\n  sample_rate_hz: 0\n"),
            "test.yaml:3: simulation.sample_rate_hz: must be a finite number > 0");
  EXPECT_EQ(error("simulation:\n  levels:\n"
                  "    - {power_w: 100, stiffness: 1.0e4, damping: 100, target_force_n: 25}\n"
                  "    - power_w: 200\n      stiffness: -1\n      damping: 1\n"
                  "      target_force_n: 25\n"),
            "test.yaml:5: simulation.levels[1].stiffness: must be a finite number > 0");
  EXPECT_EQ(error("simulation:\n  levels:\n    - {power_w: 100, damping: 1, target_force_n: 2}\n"),
            "test.yaml:3: simulation.levels[0].stiffness: missing required key");
}

}  // namespace
}  // namespace grindid::config
