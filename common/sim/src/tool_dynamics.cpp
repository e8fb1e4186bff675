#include "grindid/sim/tool_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace grindid::sim {
namespace {
constexpr double kTwoPi = 6.283185307179586;
}  // namespace

double ContactLaw::force(double x, double xdot) const {
  if (!(x > 0.0)) return 0.0;
  return std::max(0.0, std::pow(x, exponent) * (stiffness + damping * xdot));
}

ToolDynamics::ToolDynamics(double mass_kg, double mode_hz, double damping_ratio)
    : mass_(mass_kg),
      stiffness_(mass_kg * (kTwoPi * mode_hz) * (kTwoPi * mode_hz)),
      damping_(2.0 * damping_ratio * std::sqrt(stiffness_ * mass_kg)) {}

double ToolDynamics::acceleration(const ToolState& s, const ToolInput& in,
                                  const ContactLaw& law) const {
  const double spring =
      stiffness_ * (in.command_m - s.x) + damping_ * (in.command_rate_mps - s.xdot);
  return (spring + in.process_force_n - law.force(s.x, s.xdot)) / mass_;
}

ToolState ToolDynamics::step(const ToolState& s, double t, double dt, const InputAt& input,
                             const ContactLaw& law) const {
  const ToolInput begin = input(t);
  const ToolInput middle = input(t + 0.5 * dt);
  const ToolInput end = input(t + dt);
  const auto derivative = [&](const ToolState& y, const ToolInput& in) {
    return ToolState{y.xdot, acceleration(y, in, law)};
  };
  const auto advance = [](const ToolState& y, const ToolState& d, double h) {
    return ToolState{y.x + h * d.x, y.xdot + h * d.xdot};
  };
  const ToolState k1 = derivative(s, begin);
  const ToolState k2 = derivative(advance(s, k1, 0.5 * dt), middle);
  const ToolState k3 = derivative(advance(s, k2, 0.5 * dt), middle);
  const ToolState k4 = derivative(advance(s, k3, dt), end);
  return {s.x + dt / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x),
          s.xdot + dt / 6.0 * (k1.xdot + 2.0 * k2.xdot + 2.0 * k3.xdot + k4.xdot)};
}

double ToolDynamics::dynamic_stiffness(double omega, const ContactLaw& law, double x0) const {
  const double k_contact = law.exponent * law.stiffness * std::pow(x0, law.exponent - 1.0);
  const double c_contact = law.damping * std::pow(x0, law.exponent);
  return std::abs(std::complex<double>(stiffness_ + k_contact - mass_ * omega * omega,
                                       omega * (damping_ + c_contact)));
}

double ToolDynamics::contact_mode_hz(const ContactLaw& law, double x0) const {
  const double k_contact = law.exponent * law.stiffness * std::pow(x0, law.exponent - 1.0);
  return std::sqrt((stiffness_ + k_contact) / mass_) / kTwoPi;
}

}  // namespace grindid::sim
