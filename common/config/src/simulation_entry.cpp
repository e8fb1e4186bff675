#include "grindid/config/simulation_entry.hpp"

#include <stdexcept>

#include "field_error.hpp"

namespace grindid::config {
namespace {

using sim::SimulationConfig;

struct NumberField {
  const char* key;
  double SimulationConfig::*member;
};

const std::vector<NumberField>& number_fields() {
  static const std::vector<NumberField> fields = {
      {"exponent", &SimulationConfig::exponent},
      {"sample_rate_hz", &SimulationConfig::sample_rate_hz},
      {"approach_s", &SimulationConfig::approach_s},
      {"engagement_s", &SimulationConfig::engagement_s},
      {"contact_s", &SimulationConfig::contact_s},
      {"disengagement_s", &SimulationConfig::disengagement_s},
      {"gap_s", &SimulationConfig::gap_s},
      {"clearance_m", &SimulationConfig::clearance_m},
      {"lead_in_s", &SimulationConfig::lead_in_s},
      {"depth_variation", &SimulationConfig::depth_variation},
      {"depth_variation_hz", &SimulationConfig::depth_variation_hz},
      {"wheel_rpm", &SimulationConfig::wheel_rpm},
      {"wheel_amplitude_m", &SimulationConfig::wheel_amplitude_m},
      {"robot_mode_hz", &SimulationConfig::robot_mode_hz},
      {"robot_mode_amplitude_m", &SimulationConfig::robot_mode_amplitude_m},
      {"robot_mode_modulation", &SimulationConfig::robot_mode_modulation},
      {"robot_mode_modulation_hz", &SimulationConfig::robot_mode_modulation_hz},
      {"force_noise_sd_n", &SimulationConfig::force_noise_sd_n},
      {"penetration_noise_sd_m", &SimulationConfig::penetration_noise_sd_m},
      {"velocity_noise_sd_mps", &SimulationConfig::velocity_noise_sd_mps},
      {"tool_mass_kg", &SimulationConfig::tool_mass_kg},
      {"robot_damping_ratio", &SimulationConfig::robot_damping_ratio},
      {"gauge_bandwidth_hz", &SimulationConfig::gauge_bandwidth_hz},
      {"gauge_noise_sd_m", &SimulationConfig::gauge_noise_sd_m},
      {"acceleration_noise_sd_g", &SimulationConfig::acceleration_noise_sd_g},
      {"transverse_amplitude_m", &SimulationConfig::transverse_amplitude_m},
      {"tangential_force_ratio", &SimulationConfig::tangential_force_ratio},
      {"force_offset_n", &SimulationConfig::force_offset_n},
      {"force_drift_n_per_s", &SimulationConfig::force_drift_n_per_s},
      {"force_wander_n", &SimulationConfig::force_wander_n},
      {"force_wander_period_s", &SimulationConfig::force_wander_period_s},
  };
  return fields;
}

const std::vector<std::string>& level_keys() {
  static const std::vector<std::string> keys = {"power_w", "stiffness", "damping",
                                                "target_force_n"};
  return keys;
}

const std::vector<std::string>& top_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"levels", "seed", "flexible_manipulator"};
    for (const auto& f : number_fields()) k.emplace_back(f.key);
    return k;
  }();
  return keys;
}

// "levels[3].stiffness: ..." -> 3, or -1 when the message is not about one level.
int level_index(const std::string& message) {
  if (message.rfind("levels[", 0) != 0) return -1;
  try {
    return std::stoi(message.substr(7));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

sim::SimulationConfig parse_simulation(const MappingReader& simulation) {
  SimulationConfig config;
  std::vector<MappingReader> level_readers;
  if (simulation.has("levels")) {
    level_readers = simulation.sequence("levels");
    config.levels.clear();
    for (const auto& entry : level_readers) {
      sim::PowerLevel level;
      level.power_w = entry.required<double>("power_w");
      level.stiffness = entry.required<double>("stiffness");
      level.damping = entry.required<double>("damping");
      level.target_force_n = entry.required<double>("target_force_n");
      config.levels.push_back(level);
    }
  }
  for (const auto& field : number_fields()) {
    config.*field.member = simulation.optional<double>(field.key, config.*field.member);
  }
  config.seed = simulation.optional<std::uint64_t>("seed", config.seed);
  config.flexible_manipulator =
      simulation.optional<bool>("flexible_manipulator", config.flexible_manipulator);
  simulation.reject_unknown_keys();
  try {
    sim::validate_simulation(config);
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    const int level = level_index(message);
    if (level >= 0 && static_cast<std::size_t>(level) < level_readers.size()) {
      const std::string rest = message.substr(message.find('.') + 1);
      detail::fail_at_named_key(level_readers[level], rest, level_keys());
    }
    detail::fail_at_named_key(simulation, message, top_keys());
  }
  return config;
}

}  // namespace grindid::config
