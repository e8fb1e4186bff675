#include "grindid/config/estimator_entry.hpp"

#include <gtest/gtest.h>

#include "config_test_support.hpp"

namespace grindid::config {
namespace {

using test::error_of;

std::vector<estimation::EstimatorConfig> parse(const std::string& yaml) {
  const YamlDocument doc = YamlDocument::parse(yaml, "test.yaml");
  MappingReader root(doc, doc.root(), "");
  auto configs = parse_estimators(root, "estimators");
  root.reject_unknown_keys();
  return configs;
}

std::string error(const std::string& yaml) {
  return error_of(yaml, [](const MappingReader& root) { parse_estimators(root, "estimators"); });
}

TEST(EstimatorEntry, FieldsOverrideDefaults) {
  const auto configs = parse(
      "estimators:\n"
      "  - {id: a, algorithm: ukf, force_noise_sd: 0.03, initial_stiffness: 2.0e4}\n"
      "  - algorithm: rls-log\n"
      "    forgetting_factor: 0.999\n"
      "    exponent_max: 1.8\n");
  ASSERT_EQ(configs.size(), 2u);
  EXPECT_EQ(configs[0].id, "a");
  EXPECT_EQ(configs[0].algorithm, "ukf");
  EXPECT_DOUBLE_EQ(configs[0].force_noise_sd, 0.03);
  EXPECT_DOUBLE_EQ(configs[0].initial_stiffness, 2.0e4);
  EXPECT_DOUBLE_EQ(configs[0].alpha, estimation::EstimatorConfig{}.alpha);
  EXPECT_EQ(configs[1].id, "rls-log");  // defaults to the algorithm
  EXPECT_DOUBLE_EQ(configs[1].forgetting_factor, 0.999);
  EXPECT_DOUBLE_EQ(configs[1].exponent_max, 1.8);
}

TEST(EstimatorEntry, UnknownAlgorithmNamesFileLineAndKey) {
  const std::string message = error(
      "estimators:\n"
      "  - {id: a, algorithm: ukf}\n"
      "  - id: b\n"
      "    algorithm: ukff\n");
  EXPECT_EQ(message,
            "test.yaml:4: estimators[1].algorithm: unknown algorithm 'ukff' (expected ukf, ukf-n, "
            "rls, rls-log)");
}

TEST(EstimatorEntry, UnknownKeyNamesFileLineAndKey) {
  const std::string message = error(
      "estimators:\n"
      "  - id: a\n"
      "    algorithm: ukf\n"
      "    force_noise: 0.02\n");
  EXPECT_EQ(message.rfind("test.yaml:4: estimators[0].force_noise: unknown key", 0), 0u) << message;
}

TEST(EstimatorEntry, MissingAlgorithmNamesTheKey) {
  const std::string message = error("estimators:\n  - id: a\n    exponent: 1.0\n");
  EXPECT_EQ(message, "test.yaml:2: estimators[0].algorithm: missing required key");
}

TEST(EstimatorEntry, WrongTypeNamesTheKey) {
  const std::string message = error("estimators:\n  - algorithm: rls\n    nis_gate: high\n");
  EXPECT_EQ(message, "test.yaml:3: estimators[0].nis_gate: expected a finite number, got 'high'");
}

TEST(EstimatorEntry, InvalidTuningIsReportedAtTheFieldLine) {
  const std::string message = error(
      "estimators:\n"
      "  - algorithm: ukf\n"
      "    alpha: 1.0e-3\n"
      "    force_noise_sd: -1.0\n");
  EXPECT_EQ(message.rfind("test.yaml:4: estimators[0].force_noise_sd: ", 0), 0u) << message;
}

TEST(EstimatorEntry, ForceOffsetKeysAreParsed) {
  const auto configs = parse(
      "estimators:\n"
      "  - algorithm: ukf\n"
      "    estimate_force_offset: true\n"
      "    initial_force_offset_sd: 2.0\n"
      "    force_offset_process_sd: 1.0e-3\n"
      "  - algorithm: rls\n");
  ASSERT_EQ(configs.size(), 2u);
  EXPECT_TRUE(configs[0].estimate_force_offset);
  EXPECT_DOUBLE_EQ(configs[0].initial_force_offset_sd, 2.0);
  EXPECT_DOUBLE_EQ(configs[0].force_offset_process_sd, 1.0e-3);
  EXPECT_FALSE(configs[1].estimate_force_offset);  // off by default
}

TEST(EstimatorEntry, ForceOffsetErrorsNameFileLineAndKey) {
  EXPECT_EQ(
      error("estimators:\n"
            "  - algorithm: rls-log\n"
            "    estimate_force_offset: true\n")
          .rfind("test.yaml:3: estimators[0].estimate_force_offset: not available for rls-log", 0),
      0u);
  EXPECT_EQ(error("estimators:\n"
                  "  - algorithm: ukf\n"
                  "    estimate_force_offset: maybe\n")
                .rfind("test.yaml:3: estimators[0].estimate_force_offset: ", 0),
            0u);
  EXPECT_EQ(error("estimators:\n"
                  "  - algorithm: ukf-n\n"
                  "    estimate_force_offset: true\n"
                  "    force_offset_process_sd: -1\n")
                .rfind("test.yaml:4: estimators[0].force_offset_process_sd: ", 0),
            0u);
  EXPECT_EQ(error("estimators:\n"
                  "  - algorithm: rls\n"
                  "    initial_force_offset_sd: 0\n")
                .rfind("test.yaml:3: estimators[0].initial_force_offset_sd: ", 0),
            0u);
}

TEST(EstimatorEntry, DuplicateIdsAndEmptyListsAreErrors) {
  EXPECT_EQ(error("estimators:\n  - {algorithm: ukf}\n  - {algorithm: ukf}\n"),
            "test.yaml:3: estimators[1].id: duplicate estimator id 'ukf'");
  EXPECT_EQ(error("estimators: []\n").rfind("test.yaml:1: estimators: at least one", 0), 0u);
  EXPECT_EQ(error("other: 1\n"), "test.yaml:1: estimators: missing required key");
}

TEST(EstimatorEntry, KeysAreTheConfigFieldNames) {
  const auto& keys = estimator_keys();
  for (const char* key : {"id",
                          "algorithm",
                          "exponent",
                          "exponent_min",
                          "exponent_max",
                          "initial_stiffness",
                          "initial_damping",
                          "initial_stiffness_sd",
                          "initial_damping_sd",
                          "initial_exponent_sd",
                          "stiffness_process_rel",
                          "damping_process_rel",
                          "exponent_process_sd",
                          "force_noise_sd",
                          "alpha",
                          "beta",
                          "kappa",
                          "forgetting_factor",
                          "stiffness_forgetting_factor",
                          "exponent_forgetting_factor",
                          "max_covariance_trace",
                          "change_detection_samples",
                          "huber_threshold",
                          "contact_reopen_rel",
                          "min_penetration_m",
                          "min_force_n",
                          "nis_gate",
                          "force_saturation_n",
                          "nis_alarm_mean",
                          "correlation_alarm",
                          "innovation_monitor_samples",
                          "estimate_force_offset",
                          "initial_force_offset_sd",
                          "force_offset_process_sd"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  }
}

}  // namespace
}  // namespace grindid::config
