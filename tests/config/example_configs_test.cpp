// The shipped example configurations parse (they are documentation, so they must stay valid).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "config_test_support.hpp"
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

TEST(ExampleConfigs, OfflineYamlCommentedInputKeysAreRealKeys) {
  // offline.yaml shows the preprocessing keys commented out (its defaults read the simulator's
  // file). Each one, uncommented into a rig mapping as written, must be a key the parser knows.
  std::ifstream in(kConfigDir + "/offline.yaml");
  const std::regex input_key(R"(^  # ([a-z_]+): (.*?)\s*(#.*)?$)");
  const std::regex column_key(R"(^    # ([a-z_]+): (\{.*\})\s*(#.*)?$)");
  const std::string rig =
      "input:\n  columns:\n    time: {name: t}\n    acceleration_z: {name: az}\n"
      "    displacement: {name: d}\n    force_z: {name: Fz}\n  normal: [0, 0, 1]\n";
  std::size_t checked = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    std::string yaml;
    if (std::regex_match(line, m, input_key)) {
      yaml = rig + "  " + m[1].str() + ": " + m[2].str() + "\n";
    } else if (std::regex_match(line, m, column_key)) {
      yaml =
          "input:\n  columns:\n    time: {name: t}\n    " + m[1].str() + ": " + m[2].str() + "\n";
    } else {
      continue;
    }
    ++checked;
    const std::string error = test::error_of(yaml, [](const MappingReader& root) {
      parse_input_mapping(root.child("input"));
      root.reject_unknown_keys();
    });
    EXPECT_EQ(error.find("unknown key"), std::string::npos) << line << "\n" << error;
  }
  EXPECT_GE(checked, 13u);  // every commented key of offline.yaml's input section
}

}  // namespace
}  // namespace grindid::config
