#include "grindid/sim/grinding_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace grindid::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kPi = 3.141592653589793;

// Raised-cosine ramp 0 -> 1 over u in [0, 1] and its derivative: continuous x and x-dot.
double ramp(double u) {
  return 0.5 - 0.5 * std::cos(kPi * u);
}
double ramp_rate(double u) {
  return 0.5 * kPi * std::sin(kPi * u);
}

}  // namespace

GrindingSimulator::GrindingSimulator(SimulationConfig config)
    : config_(std::move(config)), rng_(config_.seed) {
  validate_simulation(config_);
  pass_duration_s_ = config_.approach_s + config_.engagement_s + config_.contact_s +
                     config_.disengagement_s + config_.gap_s;
  total_samples_ = static_cast<std::uint64_t>(std::llround(
      pass_duration_s_ * static_cast<double>(config_.levels.size()) * config_.sample_rate_hz));
  // Phases are drawn up front, before any noise, so a pass looks the same whatever is read.
  std::uniform_real_distribution<double> phase(0.0, kTwoPi);
  for (std::size_t i = 0; i < config_.levels.size(); ++i) {
    PassPhases p;
    p.wheel = phase(rng_);
    p.mode = phase(rng_);
    p.modulation = phase(rng_);
    p.depth = phase(rng_);
    phases_.push_back(p);
  }
}

double GrindingSimulator::duration_s() const {
  return static_cast<double>(total_samples_) / config_.sample_rate_hz;
}

void GrindingSimulator::loaded_penetration(std::size_t level, double t, double& x,
                                           double& xdot) const {
  const PassPhases& p = phases_[level];
  const double x0 = static_penetration_m(config_.levels[level], config_.exponent);
  const double w_depth = kTwoPi * config_.depth_variation_hz;
  const double depth = config_.depth_variation;
  const double w_wheel = kTwoPi * config_.wheel_rpm / 60.0;
  const double w_mode = kTwoPi * config_.robot_mode_hz;
  const double w_mod = kTwoPi * config_.robot_mode_modulation_hz;
  const double a_wheel = config_.wheel_amplitude_m;
  const double a_mode = config_.robot_mode_amplitude_m;
  const double m = config_.robot_mode_modulation;

  const double envelope = a_mode * (1.0 + m * std::sin(w_mod * t + p.modulation));
  const double envelope_rate = a_mode * m * w_mod * std::cos(w_mod * t + p.modulation);
  x = x0 * (1.0 + depth * std::sin(w_depth * t + p.depth)) +
      a_wheel * std::sin(w_wheel * t + p.wheel) + envelope * std::sin(w_mode * t + p.mode);
  xdot = x0 * depth * w_depth * std::cos(w_depth * t + p.depth) +
         a_wheel * w_wheel * std::cos(w_wheel * t + p.wheel) +
         envelope_rate * std::sin(w_mode * t + p.mode) +
         envelope * w_mode * std::cos(w_mode * t + p.mode);
}

GrindingSimulator::Kinematics GrindingSimulator::true_motion(std::size_t level, double tau,
                                                             double t) const {
  const SimulationConfig& c = config_;
  const double engage_begin = c.approach_s;
  const double contact_begin = engage_begin + c.engagement_s;
  const double release_begin = contact_begin + c.contact_s;
  const double gap_begin = release_begin + c.disengagement_s;
  Kinematics k;
  if (tau < engage_begin) {  // approach: -clearance -> surface
    const double u = tau / c.approach_s;
    k.x = -c.clearance_m * (1.0 - ramp(u));
    k.xdot = c.clearance_m * ramp_rate(u) / c.approach_s;
    return k;
  }
  if (tau >= gap_begin) {  // gap: retract from the surface
    const double u = c.gap_s > 0.0 ? (tau - gap_begin) / c.gap_s : 1.0;
    k.x = -c.clearance_m * ramp(u);
    k.xdot = c.gap_s > 0.0 ? -c.clearance_m * ramp_rate(u) / c.gap_s : 0.0;
    return k;
  }
  double loaded = 0.0;
  double loaded_rate = 0.0;
  loaded_penetration(level, t, loaded, loaded_rate);
  if (tau < contact_begin) {  // the vibration grows with the load as the wheel bites
    const double u = (tau - engage_begin) / c.engagement_s;
    k.x = ramp(u) * loaded;
    k.xdot = ramp_rate(u) / c.engagement_s * loaded + ramp(u) * loaded_rate;
  } else if (tau < release_begin) {
    k.x = loaded;
    k.xdot = loaded_rate;
  } else {
    const double u = (tau - release_begin) / c.disengagement_s;
    k.x = (1.0 - ramp(u)) * loaded;
    k.xdot = -ramp_rate(u) / c.disengagement_s * loaded + (1.0 - ramp(u)) * loaded_rate;
  }
  k.in_contact = k.x > 0.0;
  return k;
}

std::optional<SimSample> GrindingSimulator::next() {
  if (next_seq_ >= total_samples_) return std::nullopt;
  SimSample s;
  s.seq = next_seq_++;
  s.time_s = static_cast<double>(s.seq) / config_.sample_rate_hz;
  const auto level =
      std::min(static_cast<std::size_t>(s.time_s / pass_duration_s_), config_.levels.size() - 1);
  const double tau = s.time_s - static_cast<double>(level) * pass_duration_s_;
  const PowerLevel& truth = config_.levels[level];
  const Kinematics k = true_motion(level, tau, s.time_s);

  const double force =
      k.in_contact ? std::pow(k.x, config_.exponent) * (truth.stiffness + truth.damping * k.xdot)
                   : 0.0;
  // Always three draws in the same order, so the noise sequence depends only on the seed.
  const double force_noise = unit_normal_(rng_);
  const double penetration_noise = unit_normal_(rng_);
  const double velocity_noise = unit_normal_(rng_);
  s.force_n = force + config_.force_noise_sd_n * force_noise;
  s.penetration_m = k.x + config_.penetration_noise_sd_m * penetration_noise;
  s.velocity_mps = k.xdot + config_.velocity_noise_sd_mps * velocity_noise;
  s.power_w = truth.power_w;
  s.in_contact = k.in_contact;
  s.segment = k.in_contact ? static_cast<int>(level) : -1;
  s.true_stiffness = truth.stiffness;
  s.true_damping = truth.damping;
  s.true_exponent = config_.exponent;
  return s;
}

}  // namespace grindid::sim
