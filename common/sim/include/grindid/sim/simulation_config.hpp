// What the grinding simulator produces: power levels with their true contact parameters, the
// pass timeline, the vibration that excites the contact, and the sensor noise.
#pragma once

#include <array>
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
// Table-2-like levels for n = 1.5 (h 5e5..7e5 N/m^1.5, b 7e3..1.2e4 N*s/m^2.5), with the same
// target forces: static penetrations of 1.2..1.9 mm, as at n = 1.
std::vector<PowerLevel> exponent_1_5_levels();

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
  // Free air before the first approach, the tool at rest at the clearance: a rig recording
  // starts like this while the amplifiers settle, and it lets a force tare learn the offset's
  // drift before the first contact. 0 keeps the files as they always were.
  double lead_in_s = 0.0;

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

  // Flexible-manipulator mode (off: x is prescribed as above). The tool tip is a mass on the
  // robot's structural mode, a lightly damped spring (free frequency robot_mode_hz) whose other
  // end follows the commanded path, in series with the Hunt-Crossley contact:
  //   m x'' = k (u - x) + c (u' - x') + f_process(t) - F(x, x')
  // u is chosen so the quasi-static penetration follows the pass timeline and depth variation;
  // f_process (wheel tone and a force near the mode, amplitudes set so the linearised response
  // has wheel_amplitude_m / robot_mode_amplitude_m at x0) excites the vibration. Force and
  // motion then come from one dynamics.
  bool flexible_manipulator = false;
  double tool_mass_kg = 10.0;         // modal mass of the tool tip
  double robot_damping_ratio = 0.05;  // of the free mode: lightly damped

  // Raw sensor channels (GrindingSimulator fills them in every mode; the raw CSV writes them).
  // Sensor frame: `sensor_normal` is the contact normal (into the workpiece) in that frame.
  std::array<double, 3> sensor_normal{0.0, 0.0, 1.0};
  // Depth gauge: penetration through a first-order lag (bandwidth, -3 dB) plus white noise.
  double gauge_bandwidth_hz = 5.0;
  double gauge_noise_sd_m = 1.0e-6;
  // Accelerometer: the tool's acceleration, white noise per axis in g.
  double acceleration_noise_sd_g = 2.0e-4;
  // Transverse tool motion: the spindle's rotating imbalance, a circle of this radius at the
  // wheel frequency in the plane normal to the contact, present whenever the spindle turns.
  double transverse_amplitude_m = 2.0e-5;
  // Dynamometer: contact force along the normal plus the grinding (tangential) force
  // tangential_force_ratio * F along the feed direction, plus per axis a slowly drifting offset
  //   offset_i(t) = w_i * (force_offset_n + force_drift_n_per_s * t)
  //                 + force_wander_n * sin(2 pi t / force_wander_period_s + 2 pi i / 3)
  // (w = 0.5, -0.8, 1: a charge amplifier's leakage differs per axis), plus force_noise_sd_n.
  double tangential_force_ratio = 0.4;
  double force_offset_n = 3.0;
  double force_drift_n_per_s = 0.02;
  double force_wander_n = 0.2;
  double force_wander_period_s = 300.0;

  std::uint64_t seed = 1;
};

// Throws std::invalid_argument whose message starts with the offending field name
// ("levels[2].stiffness: must be > 0"), so config parsing can point at the YAML key.
void validate_simulation(const SimulationConfig& config);

// Static penetration of a level: (F_target / h)^(1/n).
double static_penetration_m(const PowerLevel& level, double exponent);

}  // namespace grindid::sim
