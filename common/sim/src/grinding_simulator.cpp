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

// Step of the central differences taken on analytic signals: far below a sample period, far
// above rounding (x'' from x-dot to ~1e-6 m/s^2).
constexpr double kDifferenceStep_s = 1.0e-6;
// Flexible mode: RK4 step at most this long.
constexpr double kMaxToolStep_s = 1.0 / 8192.0;

}  // namespace

GrindingSimulator::GrindingSimulator(SimulationConfig config)
    : config_(std::move(config)), rng_(config_.seed), sensors_(config_) {
  validate_simulation(config_);
  pass_duration_s_ = config_.approach_s + config_.engagement_s + config_.contact_s +
                     config_.disengagement_s + config_.gap_s;
  total_samples_ = static_cast<std::uint64_t>(std::llround(
      (config_.lead_in_s + pass_duration_s_ * static_cast<double>(config_.levels.size())) *
      config_.sample_rate_hz));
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
  if (config_.flexible_manipulator) {
    tool_.emplace(config_.tool_mass_kg, config_.robot_mode_hz, config_.robot_damping_ratio);
    const double w_wheel = kTwoPi * config_.wheel_rpm / 60.0;
    const double w_mode = kTwoPi * config_.robot_mode_hz;
    for (const PowerLevel& level : config_.levels) {
      const ContactLaw law{level.stiffness, level.damping, config_.exponent};
      const double x0 = static_penetration_m(level, config_.exponent);
      process_.push_back(
          {config_.wheel_amplitude_m * tool_->dynamic_stiffness(w_wheel, law, x0),
           config_.robot_mode_amplitude_m * tool_->dynamic_stiffness(w_mode, law, x0)});
    }
    const double period = 1.0 / config_.sample_rate_hz;
    tool_step_s_ = period / std::ceil(period / kMaxToolStep_s);
    // At rest at the start of the first approach, where the command puts it.
    tool_state_ = {tool_input(0.0).command_m, 0.0};
  }
}

std::size_t GrindingSimulator::level_at(double t) const {
  const double since_lead_in = t - config_.lead_in_s;
  if (!(since_lead_in > 0.0)) return 0;
  return std::min(static_cast<std::size_t>(since_lead_in / pass_duration_s_),
                  config_.levels.size() - 1);
}

double GrindingSimulator::pass_time(std::size_t level, double t) const {
  // The lead-in holds the start of the first approach (the tool at rest in free air).
  return std::max(0.0, t - config_.lead_in_s - static_cast<double>(level) * pass_duration_s_);
}

double GrindingSimulator::duration_s() const {
  return static_cast<double>(total_samples_) / config_.sample_rate_hz;
}

void GrindingSimulator::loaded_penetration(std::size_t level, double t, bool vibration, double& x,
                                           double& xdot) const {
  const PassPhases& p = phases_[level];
  const double x0 = static_penetration_m(config_.levels[level], config_.exponent);
  const double w_depth = kTwoPi * config_.depth_variation_hz;
  const double depth = config_.depth_variation;
  const double w_wheel = kTwoPi * config_.wheel_rpm / 60.0;
  const double w_mode = kTwoPi * config_.robot_mode_hz;
  const double w_mod = kTwoPi * config_.robot_mode_modulation_hz;
  const double a_wheel = vibration ? config_.wheel_amplitude_m : 0.0;
  const double a_mode = vibration ? config_.robot_mode_amplitude_m : 0.0;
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
                                                             double t, bool vibration) const {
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
  loaded_penetration(level, t, vibration, loaded, loaded_rate);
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

double GrindingSimulator::prescribed_acceleration(std::size_t level, double tau, double t) const {
  const double h = kDifferenceStep_s;
  return (true_motion(level, tau + h, t + h).xdot - true_motion(level, tau - h, t - h).xdot) /
         (2.0 * h);
}

ToolInput GrindingSimulator::tool_input(double t) const {
  const SimulationConfig& c = config_;
  const std::size_t level = level_at(t);
  const double tau = pass_time(level, t);
  const PowerLevel& truth = c.levels[level];
  const double k = tool_->stiffness_n_per_m();
  const double engage_begin = c.approach_s;
  const double contact_begin = engage_begin + c.engagement_s;
  const double release_begin = contact_begin + c.contact_s;
  const double gap_begin = release_begin + c.disengagement_s;
  // Quasi-static target: the pass timeline without vibration, except at its end: the robot
  // lifts the tool to the clearance slowly, over the disengagement and the gap, while the
  // process forces die out in the disengagement (spark-out); the tool leaves the surface once
  // the vibration has decayed, instead of bouncing as a vibrating tool on a retract would.
  // Command: where the robot must aim so that the spring balances the contact force at the
  // target: u = x_s + h x_s^n / k.
  const auto command = [&](double time_s) {
    const double tau_at = pass_time(level, time_s);
    double x = 0.0;
    if (tau_at < release_begin) {
      x = true_motion(level, tau_at, time_s, /*vibration=*/false).x;
    } else {
      double loaded = 0.0;
      double loaded_rate = 0.0;
      loaded_penetration(level, time_s, /*vibration=*/false, loaded, loaded_rate);
      const double lift_s = c.disengagement_s + c.gap_s;
      const double lift = lift_s > 0.0 ? ramp((tau_at - release_begin) / lift_s) : 1.0;
      x = (1.0 - lift) * loaded - lift * c.clearance_m;
    }
    return x + (x > 0.0 ? truth.stiffness * std::pow(x, c.exponent) / k : 0.0);
  };
  ToolInput in;
  in.command_m = command(t);
  in.command_rate_mps =
      (command(t + kDifferenceStep_s) - command(t - kDifferenceStep_s)) / (2.0 * kDifferenceStep_s);

  // Process forces: present while the wheel grinds, growing with the square of the ramps.
  double envelope = 0.0;
  if (tau >= engage_begin && tau < contact_begin) {
    envelope = ramp((tau - engage_begin) / c.engagement_s);
  } else if (tau >= contact_begin && tau < release_begin) {
    envelope = 1.0;
  } else if (tau >= release_begin && tau < gap_begin) {
    envelope = 1.0 - ramp((tau - release_begin) / c.disengagement_s);
  }
  envelope *= envelope;
  if (envelope > 0.0) {
    const PassPhases& p = phases_[level];
    const ProcessForce& f = process_[level];
    const double w_wheel = kTwoPi * c.wheel_rpm / 60.0;
    const double w_mode = kTwoPi * c.robot_mode_hz;
    const double w_mod = kTwoPi * c.robot_mode_modulation_hz;
    const double beat = 1.0 + c.robot_mode_modulation * std::sin(w_mod * t + p.modulation);
    in.process_force_n = envelope * (f.wheel_n * std::sin(w_wheel * t + p.wheel) +
                                     f.mode_n * beat * std::sin(w_mode * t + p.mode));
  }
  return in;
}

GrindingSimulator::Kinematics GrindingSimulator::flexible_motion(double t) {
  const PowerLevel& truth = config_.levels[level_at(t)];
  // The contact law of the level the tool is in at each instant of the step.
  const auto law_at = [&](double time_s) {
    const PowerLevel& l = config_.levels[level_at(time_s)];
    return ContactLaw{l.stiffness, l.damping, config_.exponent};
  };
  const ToolDynamics::InputAt input = [this](double time_s) { return tool_input(time_s); };
  // Integrate from the last state up to t, in equal steps of at most kMaxToolStep_s.
  const auto steps = static_cast<std::uint64_t>(std::llround((t - tool_time_s_) / tool_step_s_));
  const double start = tool_time_s_;
  for (std::uint64_t j = 0; j < steps; ++j) {
    const double from = start + static_cast<double>(j) * tool_step_s_;
    tool_state_ = tool_->step(tool_state_, from, tool_step_s_, input, law_at(from));
  }
  tool_time_s_ = t;
  Kinematics k;
  k.x = tool_state_.x;
  k.xdot = tool_state_.xdot;
  k.xddot = tool_->acceleration(tool_state_, tool_input(t),
                                ContactLaw{truth.stiffness, truth.damping, config_.exponent});
  k.in_contact = k.x > 0.0;
  return k;
}

std::optional<SimSample> GrindingSimulator::next() {
  if (next_seq_ >= total_samples_) return std::nullopt;
  SimSample s;
  s.seq = next_seq_++;
  s.time_s = static_cast<double>(s.seq) / config_.sample_rate_hz;
  const std::size_t level = level_at(s.time_s);
  const double tau = pass_time(level, s.time_s);
  const PowerLevel& truth = config_.levels[level];
  Kinematics k;
  if (tool_) {
    k = flexible_motion(s.time_s);
  } else {
    k = true_motion(level, tau, s.time_s);
    // At rest during the lead-in (the held start of the approach).
    k.xddot = s.time_s < config_.lead_in_s ? 0.0 : prescribed_acceleration(level, tau, s.time_s);
  }
  const ContactLaw law{truth.stiffness, truth.damping, config_.exponent};
  const double force =
      tool_          ? law.force(k.x, k.xdot)
      : k.in_contact ? std::pow(k.x, config_.exponent) * (truth.stiffness + truth.damping * k.xdot)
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
  s.true_penetration_m = k.x;
  s.true_velocity_mps = k.xdot;
  s.true_acceleration_mps2 = k.xddot;
  s.true_force_n = force;
  s.raw = sensors_.measure(s.time_s, k.x, k.xddot, force);
  return s;
}

}  // namespace grindid::sim
