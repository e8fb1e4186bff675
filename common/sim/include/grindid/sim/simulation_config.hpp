// What the grinding simulator produces: power levels with their true contact parameters, the
// pass timeline, the vibration that excites the contact, and the sensor noise.
#pragma once

#include <cstdint>
#include <vector>

namespace grindid::sim {

// One grinding pass at a fixed power set-point. Units: h N/m^n, b N*s/m^(n+1).
struct PowerLevel {
  double power_w = 0.0;
  double stiffness = 0.0;
  double damping = 0.0;
  // Mean contact force wanted during the pass; sets the static penetration x0 = (F/h)^(1/n),
  // so a run with another exponent sees the same forces.
  double target_force_n = 0.0;
};

// The five levels of the paper's Table 2, UKF column, with target forces rising with power.
std::vector<PowerLevel> table2_levels();

struct SimulationConfig {
  std::vector<PowerLevel> levels = table2_levels();
  double exponent = 1.0;  // Hunt-Crossley n, shared by every level
  double sample_rate_hz = 512.0;

  // Timeline of each pass: approach (no contact) -> engagement (ramp in) -> contact ->
  // disengagement (ramp out) -> gap (retract). Ramps are raised cosines, so x and x-dot
  // stay continuous.
  double approach_s = 1.0;
  double engagement_s = 0.5;
  double contact_s = 10.0;
  double disengagement_s = 0.5;
  double gap_s = 1.0;
  double clearance_m = 2.0e-3;  // tool distance from the surface between passes

  // Slow variation of the static penetration along the pass (surface form error and path
  // tracking): x0 * (1 + depth_variation * sin(2 pi depth_variation_hz t + phase)).
  double depth_variation = 0.1;
  double depth_variation_hz = 0.3;

  // Contact vibration in x (see grinding_simulator.hpp for why these values).
  double wheel_rpm = 3225.0;
  double wheel_amplitude_m = 1.0e-4;
  double robot_mode_hz = 22.0;
  double robot_mode_amplitude_m = 5.0e-4;
  double robot_mode_modulation = 0.2;      // relative depth of the mode's slow amplitude beat
  double robot_mode_modulation_hz = 0.35;  // rate of that beat

  // White Gaussian sensor noise, standard deviations.
  double force_noise_sd_n = 0.02;
  double penetration_noise_sd_m = 1.0e-6;
  double velocity_noise_sd_mps = 5.0e-4;

  std::uint64_t seed = 1;
};

// Throws std::invalid_argument whose message starts with the offending field name
// ("levels[2].stiffness: must be > 0"), so config parsing can point at the YAML key.
void validate_simulation(const SimulationConfig& config);

// Static penetration of a level: (F_target / h)^(1/n).
double static_penetration_m(const PowerLevel& level, double exponent);

}  // namespace grindid::sim
