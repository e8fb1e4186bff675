// The shipped example configurations parse (they are documentation, so they must stay valid).
#include <gtest/gtest.h>

#include <filesystem>

#include "grindid/config/estimator_entry.hpp"
#include "grindid/config/input_mapping.hpp"
#include "grindid/config/simulation_entry.hpp"

namespace grindid::config {
namespace {

const std::string kConfigDir = GRINDID_CONFIG_DIR;

TEST(ExampleConfigs, SimYamlParses) {
  const YamlDocument doc = YamlDocument::load(kConfigDir + "/sim.yaml");
  MappingReader root(doc, doc.root(), "");
  const sim::SimulationConfig c = parse_simulation(root.child("simulation"));
  root.reject_unknown_keys();
  EXPECT_EQ(c.levels.size(), 5u);
}

TEST(ExampleConfigs, OfflineYamlHasOneEstimatorPerAlgorithm) {
  const YamlDocument doc = YamlDocument::load(kConfigDir + "/offline.yaml");
  MappingReader root(doc, doc.root(), "");
  const InputMapping input = parse_input_mapping(root.child("input"));
  const auto estimators = parse_estimators(root, "estimators");
  std::vector<std::string> algorithms;
  for (const auto& e : estimators) algorithms.push_back(e.algorithm);
  EXPECT_EQ(algorithms, estimation::known_algorithms());
  EXPECT_EQ(input.penetration->name, simulator_input_mapping().penetration->name);
}

}  // namespace
}  // namespace grindid::config
