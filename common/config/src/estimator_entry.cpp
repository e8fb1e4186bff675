#include "grindid/config/estimator_entry.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "field_error.hpp"

namespace grindid::config {
namespace {

using estimation::EstimatorConfig;

struct NumberField {
  const char* key;
  double EstimatorConfig::*member;
};

// Every numeric EstimatorConfig field, by its YAML key (= the field name).
const std::vector<NumberField>& number_fields() {
  static const std::vector<NumberField> fields = {
      {"exponent", &EstimatorConfig::exponent},
      {"exponent_min", &EstimatorConfig::exponent_min},
      {"exponent_max", &EstimatorConfig::exponent_max},
      {"initial_stiffness", &EstimatorConfig::initial_stiffness},
      {"initial_damping", &EstimatorConfig::initial_damping},
      {"initial_stiffness_sd", &EstimatorConfig::initial_stiffness_sd},
      {"initial_damping_sd", &EstimatorConfig::initial_damping_sd},
      {"initial_exponent_sd", &EstimatorConfig::initial_exponent_sd},
      {"stiffness_process_rel", &EstimatorConfig::stiffness_process_rel},
      {"damping_process_rel", &EstimatorConfig::damping_process_rel},
      {"exponent_process_sd", &EstimatorConfig::exponent_process_sd},
      {"force_noise_sd", &EstimatorConfig::force_noise_sd},
      {"alpha", &EstimatorConfig::alpha},
      {"beta", &EstimatorConfig::beta},
      {"kappa", &EstimatorConfig::kappa},
      {"forgetting_factor", &EstimatorConfig::forgetting_factor},
      {"stiffness_forgetting_factor", &EstimatorConfig::stiffness_forgetting_factor},
      {"exponent_forgetting_factor", &EstimatorConfig::exponent_forgetting_factor},
      {"max_covariance_trace", &EstimatorConfig::max_covariance_trace},
      {"min_penetration_m", &EstimatorConfig::min_penetration_m},
      {"min_force_n", &EstimatorConfig::min_force_n},
      {"nis_gate", &EstimatorConfig::nis_gate},
      {"force_saturation_n", &EstimatorConfig::force_saturation_n},
      {"nis_alarm_mean", &EstimatorConfig::nis_alarm_mean},
      {"correlation_alarm", &EstimatorConfig::correlation_alarm},
      {"huber_threshold", &EstimatorConfig::huber_threshold},
      {"contact_reopen_rel", &EstimatorConfig::contact_reopen_rel},
      {"initial_force_offset_sd", &EstimatorConfig::initial_force_offset_sd},
      {"force_offset_process_sd", &EstimatorConfig::force_offset_process_sd},
  };
  return fields;
}

struct IntegerField {
  const char* key;
  int EstimatorConfig::*member;
};

const std::vector<IntegerField>& integer_fields() {
  static const std::vector<IntegerField> fields = {
      {"change_detection_samples", &EstimatorConfig::change_detection_samples},
      {"innovation_monitor_samples", &EstimatorConfig::innovation_monitor_samples},
  };
  return fields;
}

std::string algorithm_list() {
  std::string list;
  for (const auto& name : estimation::known_algorithms()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

const std::vector<std::string>& estimator_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"id", "algorithm"};
    for (const auto& f : number_fields()) k.emplace_back(f.key);
    for (const auto& f : integer_fields()) k.emplace_back(f.key);
    k.emplace_back("estimate_force_offset");
    return k;
  }();
  return keys;
}

EstimatorConfig parse_estimator(const MappingReader& entry) {
  EstimatorConfig config;
  config.algorithm = entry.required<std::string>("algorithm");
  const auto& known = estimation::known_algorithms();
  if (std::find(known.begin(), known.end(), config.algorithm) == known.end()) {
    entry.fail("algorithm",
               "unknown algorithm '" + config.algorithm + "' (expected " + algorithm_list() + ")");
  }
  config.id = entry.optional<std::string>("id", config.algorithm);
  if (config.id.empty()) entry.fail("id", "must not be empty");
  for (const auto& field : number_fields()) {
    config.*field.member = entry.optional<double>(field.key, config.*field.member);
  }
  for (const auto& field : integer_fields()) {
    config.*field.member = entry.optional<int>(field.key, config.*field.member);
  }
  config.estimate_force_offset =
      entry.optional<bool>("estimate_force_offset", config.estimate_force_offset);
  entry.reject_unknown_keys();
  try {
    estimation::make_estimator(config);
  } catch (const std::invalid_argument& error) {
    detail::fail_at_named_key(entry, error.what(), estimator_keys());
  }
  return config;
}

std::vector<EstimatorConfig> parse_estimators(const MappingReader& parent, const std::string& key) {
  const auto entries = parent.sequence(key);
  if (entries.empty()) parent.fail(key, "at least one estimator is needed");
  std::vector<EstimatorConfig> configs;
  std::set<std::string> ids;
  for (const auto& entry : entries) {
    configs.push_back(parse_estimator(entry));
    if (!ids.insert(configs.back().id).second) {
      entry.fail("id", "duplicate estimator id '" + configs.back().id + "'");
    }
  }
  return configs;
}

}  // namespace grindid::config
