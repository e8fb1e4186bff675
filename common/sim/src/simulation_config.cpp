#include "grindid/sim/simulation_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grindid::sim {
namespace {

[[noreturn]] void invalid(const std::string& field, const std::string& message) {
  throw std::invalid_argument(field + ": " + message);
}

void require_finite_at_least(const std::string& field, double value, double minimum) {
  if (!std::isfinite(value) || value < minimum) {
    invalid(field, "must be a finite number >= " + std::to_string(minimum));
  }
}

void require_positive(const std::string& field, double value) {
  if (!std::isfinite(value) || value <= 0.0) invalid(field, "must be a finite number > 0");
}

// Peak deviation of the contact vibration from x0.
double peak_vibration_m(const SimulationConfig& c) {
  return c.wheel_amplitude_m + c.robot_mode_amplitude_m * (1.0 + c.robot_mode_modulation);
}

}  // namespace

std::vector<PowerLevel> table2_levels() {
  // Paper, Table 2, UKF column; target forces chosen to rise with power.
  return {
      {500.0, 1.64e4, 222.2, 20.0},  {1500.0, 1.79e4, 257.8, 30.0}, {2000.0, 1.83e4, 310.2, 40.0},
      {2500.0, 1.97e4, 346.8, 50.0}, {3000.0, 2.19e4, 373.2, 60.0},
  };
}

std::vector<PowerLevel> exponent_1_5_levels() {
  return {
      {500.0, 5.0e5, 7.0e3, 20.0},   {1500.0, 5.5e5, 8.0e3, 30.0}, {2000.0, 6.0e5, 9.5e3, 40.0},
      {2500.0, 6.5e5, 1.05e4, 50.0}, {3000.0, 7.0e5, 1.2e4, 60.0},
  };
}

double static_penetration_m(const PowerLevel& level, double exponent) {
  return std::pow(level.target_force_n / level.stiffness, 1.0 / exponent);
}

void validate_simulation(const SimulationConfig& c) {
  if (c.levels.empty()) invalid("levels", "at least one power level is needed");
  if (!std::isfinite(c.exponent) || c.exponent < 0.5 || c.exponent > 3.0) {
    invalid("exponent", "must be within [0.5, 3]");
  }
  require_positive("sample_rate_hz", c.sample_rate_hz);
  require_finite_at_least("approach_s", c.approach_s, 0.0);
  require_finite_at_least("engagement_s", c.engagement_s, 0.0);
  require_positive("contact_s", c.contact_s);
  require_finite_at_least("disengagement_s", c.disengagement_s, 0.0);
  require_finite_at_least("gap_s", c.gap_s, 0.0);
  require_finite_at_least("clearance_m", c.clearance_m, 0.0);
  require_finite_at_least("lead_in_s", c.lead_in_s, 0.0);
  if (!std::isfinite(c.depth_variation) || c.depth_variation < 0.0 || c.depth_variation > 0.5) {
    invalid("depth_variation", "must be within [0, 0.5]");
  }
  require_finite_at_least("depth_variation_hz", c.depth_variation_hz, 0.0);
  require_finite_at_least("wheel_rpm", c.wheel_rpm, 0.0);
  require_finite_at_least("wheel_amplitude_m", c.wheel_amplitude_m, 0.0);
  require_finite_at_least("robot_mode_hz", c.robot_mode_hz, 0.0);
  require_finite_at_least("robot_mode_amplitude_m", c.robot_mode_amplitude_m, 0.0);
  if (!std::isfinite(c.robot_mode_modulation) || c.robot_mode_modulation < 0.0 ||
      c.robot_mode_modulation >= 1.0) {
    invalid("robot_mode_modulation", "must be within [0, 1)");
  }
  require_finite_at_least("robot_mode_modulation_hz", c.robot_mode_modulation_hz, 0.0);
  require_finite_at_least("force_noise_sd_n", c.force_noise_sd_n, 0.0);
  require_finite_at_least("penetration_noise_sd_m", c.penetration_noise_sd_m, 0.0);
  require_finite_at_least("velocity_noise_sd_mps", c.velocity_noise_sd_mps, 0.0);

  if (c.flexible_manipulator) {
    require_positive("tool_mass_kg", c.tool_mass_kg);
    require_positive("robot_mode_hz", c.robot_mode_hz);
    if (!std::isfinite(c.robot_damping_ratio) || c.robot_damping_ratio <= 0.0 ||
        c.robot_damping_ratio >= 1.0) {
      invalid("robot_damping_ratio", "must be within (0, 1)");
    }
  }
  const double normal_length =
      std::sqrt(c.sensor_normal[0] * c.sensor_normal[0] + c.sensor_normal[1] * c.sensor_normal[1] +
                c.sensor_normal[2] * c.sensor_normal[2]);
  if (!std::isfinite(normal_length) || normal_length < 1.0e-9) {
    invalid("sensor_normal", "must be a finite vector of non-zero length");
  }
  require_positive("gauge_bandwidth_hz", c.gauge_bandwidth_hz);
  require_finite_at_least("gauge_noise_sd_m", c.gauge_noise_sd_m, 0.0);
  require_finite_at_least("acceleration_noise_sd_g", c.acceleration_noise_sd_g, 0.0);
  require_finite_at_least("transverse_amplitude_m", c.transverse_amplitude_m, 0.0);
  require_finite_at_least("tangential_force_ratio", c.tangential_force_ratio, 0.0);
  if (!std::isfinite(c.force_offset_n)) invalid("force_offset_n", "must be finite");
  if (!std::isfinite(c.force_drift_n_per_s)) invalid("force_drift_n_per_s", "must be finite");
  require_finite_at_least("force_wander_n", c.force_wander_n, 0.0);
  require_positive("force_wander_period_s", c.force_wander_period_s);

  const double nyquist_hz = 0.5 * c.sample_rate_hz;
  if (c.wheel_rpm / 60.0 >= nyquist_hz) invalid("wheel_rpm", "wheel frequency is above Nyquist");
  if (c.robot_mode_hz >= nyquist_hz) invalid("robot_mode_hz", "mode frequency is above Nyquist");

  for (std::size_t i = 0; i < c.levels.size(); ++i) {
    const std::string prefix = "levels[" + std::to_string(i) + "].";
    const PowerLevel& level = c.levels[i];
    require_finite_at_least(prefix + "power_w", level.power_w, 0.0);
    require_positive(prefix + "stiffness", level.stiffness);
    require_finite_at_least(prefix + "damping", level.damping, 0.0);
    require_positive(prefix + "target_force_n", level.target_force_n);
    // The tool must not lose contact inside a pass: keep the vibration below the lowest x0.
    const double x0 = static_penetration_m(level, c.exponent);
    if (peak_vibration_m(c) >= (0.9 - c.depth_variation) * x0) {
      invalid(prefix + "target_force_n",
              "static penetration " + std::to_string(x0) +
                  " m is too small for the vibration amplitude (wheel_amplitude_m + "
                  "robot_mode_amplitude_m * (1 + robot_mode_modulation) must stay below "
                  "(0.9 - depth_variation) * x0)");
    }
  }
}

}  // namespace grindid::sim
