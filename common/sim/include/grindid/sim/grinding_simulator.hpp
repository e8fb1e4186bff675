// A deterministic (per seed) simulation of a flexible robot grinding a stiff workpiece at several
// power levels, generating the same signals the real cell records: penetration x, its rate
// x-dot, the normal force F and the power set-point, sampled at 512 Hz.
//
// Physics: while in contact F = h x^n + b x^n x-dot (Hunt-Crossley, paper eq. 1). x is the
// static penetration x0 of the pass, varying slowly by +-10 % (0.3 Hz) with the surface form
// and the path tracking of the arm, plus a contact vibration:
//   * the wheel tone at the spindle frequency (3225 rpm = 53.75 Hz), from cup run-out and
//     imbalance: 0.1 mm, i.e. ~1.2 g at the end effector;
//   * the robot's dominant structural mode (~22 Hz for a SCOMPI-type arm), excited by the
//     process: 0.5 mm (~1 g); real responses beat slowly, so its amplitude is modulated
//     (20 % at 0.35 Hz). High-removal robotic grinding shows end-effector vibration of this
//     order, which is why the paper identifies the contact from it.
// Both stay below x0 so the tool never loses contact inside a pass. Together they give an
// x-dot rms of about 5.5 cm/s. The damping force b x^n x-dot is then only ~0.015-0.06 N,
// comparable to the force noise, so b is identifiable only statistically:
//   sd(b)/b ~ sigma / (b * rms(x^n x-dot) * sqrt(N)),
// sigma = the 0.02 N force noise plus the 1 um penetration noise seen through h (~0.016 N at
// n = 1). Over a 10 s pass at 512 Hz that is ~2.4 % at 500 W (n = 1; measured over 40 seeds by
// least squares), 0.7 % at 3000 W; less at n = 1.5. h is identified to ~1e-5. The slow depth
// variation spreads log x, which is what separates n from h (without it, at n = 1.5 the
// penetration is ~12 mm and the vibration alone moves log x by only ~3 %).
// Outside a pass the tool is in free air: no vibration is applied (it is contact-excited) and
// the force sensor only shows its noise.
// Noise: white Gaussian on F (0.02 N, a dynamometer's resolution), on x (1 um) and on x-dot
// (0.5 mm/s, about what a differentiated 1 um displacement gives after low-pass filtering).
//
// Flexible-manipulator mode (config.flexible_manipulator): the same timeline and depth
// variation are the quasi-static target, but x comes from ToolDynamics (tool_dynamics.hpp),
// the robot's mode in series with the contact, driven by process forces at the wheel and mode
// frequencies whose amplitudes give the configured vibration amplitudes (linearised at x0).
// The process forces grow with the square of the engagement ramp, so the light initial contact
// is not shaken off the surface, and die out the same way in the disengagement (spark-out)
// while the robot lifts the tool slowly over the disengagement and the gap: the vibration has
// decayed when the tool leaves, so it leaves once instead of bouncing. (A faster lift leaves
// a depth gauge's lag error on the last, lightly loaded samples of the contact.) Integrated by
// RK4 at >= 8192 Hz between samples.
//
// Every sample also carries the raw sensor channels (raw_sensors.hpp): 3-axis acceleration,
// a lagging depth gauge, a 3-axis dynamometer with drifting offsets, at the sample rate.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "grindid/sim/raw_sensors.hpp"
#include "grindid/sim/simulation_config.hpp"
#include "grindid/sim/tool_dynamics.hpp"

namespace grindid::sim {

// One sample as the sensors report it, plus the truth behind it.
struct SimSample {
  std::uint64_t seq = 0;
  double time_s = 0.0;
  double penetration_m = 0.0;  // measured (noisy); negative = distance from the surface
  double velocity_mps = 0.0;   // measured (noisy)
  double force_n = 0.0;        // measured (noisy)
  double power_w = 0.0;        // set-point of the current pass
  bool in_contact = false;     // true penetration > 0
  int segment = -1;            // index of the pass while in contact, -1 outside contact
  double true_stiffness = 0.0;
  double true_damping = 0.0;
  double true_exponent = 1.0;
  // The truth behind the measurements, along the normal.
  double true_penetration_m = 0.0;
  double true_velocity_mps = 0.0;
  double true_acceleration_mps2 = 0.0;
  double true_force_n = 0.0;
  RawChannels raw;  // the raw sensors (sensor frame, SI)
};

class GrindingSimulator {
 public:
  // Throws std::invalid_argument (see validate_simulation).
  explicit GrindingSimulator(SimulationConfig config);

  // The next sample, or nullopt after the last pass.
  std::optional<SimSample> next();

  std::uint64_t total_samples() const { return total_samples_; }
  double duration_s() const;
  const SimulationConfig& config() const { return config_; }

 private:
  struct Kinematics {
    double x = 0.0;
    double xdot = 0.0;
    double xddot = 0.0;
    bool in_contact = false;
  };
  // Random phases of the vibration components of one pass.
  struct PassPhases {
    double wheel = 0.0;
    double mode = 0.0;
    double modulation = 0.0;
    double depth = 0.0;
  };

  // Pass index and time within the pass at time t.
  std::size_t level_at(double time_s) const;
  double pass_time(std::size_t level, double time_s) const;
  // Prescribed x, x-dot (vibration: with the contact vibration; else the quasi-static target).
  Kinematics true_motion(std::size_t level, double pass_time_s, double time_s,
                         bool vibration = true) const;
  // Loaded penetration (x0 with its slow variation, plus vibration) and its derivative.
  void loaded_penetration(std::size_t level, double time_s, bool vibration, double& x,
                          double& xdot) const;
  // Prescribed mode: x'' by a central difference of the analytic x-dot.
  double prescribed_acceleration(std::size_t level, double pass_time_s, double time_s) const;
  // Flexible mode: the robot command and process force at time t, and the motion.
  ToolInput tool_input(double time_s) const;
  Kinematics flexible_motion(double time_s);

  // Flexible mode: process-force amplitudes per level (wheel, mode), from the configured
  // vibration amplitudes through the linearised dynamic stiffness at x0.
  struct ProcessForce {
    double wheel_n = 0.0;
    double mode_n = 0.0;
  };

  SimulationConfig config_;
  double pass_duration_s_ = 0.0;
  std::uint64_t total_samples_ = 0;
  std::uint64_t next_seq_ = 0;
  std::vector<PassPhases> phases_;
  std::optional<ToolDynamics> tool_;
  std::vector<ProcessForce> process_;
  ToolState tool_state_;
  double tool_time_s_ = 0.0;
  double tool_step_s_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  RawSensorModel sensors_;
};

}  // namespace grindid::sim
