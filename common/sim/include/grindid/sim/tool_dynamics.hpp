// The flexible manipulator: the tool tip as a mass m on the robot's dominant structural mode (a
// spring k and damper c whose far end follows the commanded position u), in series with the
// Hunt-Crossley contact of the workpiece:
//   m x'' = k (u - x) + c (u' - x') + f_process - F(x, x'),
//   F = max(0, x^n (h + b x'))  for x > 0, else 0    (paper eq. 1; the tool cannot pull)
// x is the penetration (> 0 in contact). Integrated with classical Runge-Kutta 4; the caller
// picks the step (a few kHz keeps the 54 Hz wheel tone's phase error far below the sensors').
#pragma once

#include <functional>

namespace grindid::sim {

struct ContactLaw {
  double stiffness = 0.0;  // h, N/m^n
  double damping = 0.0;    // b, N*s/m^(n+1)
  double exponent = 1.0;   // n
  double force(double x, double xdot) const;
};

struct ToolState {
  double x = 0.0;
  double xdot = 0.0;
};

// What drives the tool at one instant.
struct ToolInput {
  double command_m = 0.0;         // u
  double command_rate_mps = 0.0;  // u'
  double process_force_n = 0.0;   // f_process, along the normal
};

class ToolDynamics {
 public:
  using InputAt = std::function<ToolInput(double time_s)>;

  // k = m (2 pi f)^2, c = 2 zeta sqrt(k m): f is the free (out-of-contact) mode frequency.
  ToolDynamics(double mass_kg, double mode_hz, double damping_ratio);

  double mass_kg() const { return mass_; }
  double stiffness_n_per_m() const { return stiffness_; }
  double damping_ns_per_m() const { return damping_; }

  double acceleration(const ToolState& s, const ToolInput& in, const ContactLaw& law) const;
  // The state dt later (one RK4 step from time_s).
  ToolState step(const ToolState& s, double time_s, double dt, const InputAt& input,
                 const ContactLaw& law) const;

  // Linearised about a static penetration x0 > 0: contact stiffness n h x0^(n-1) and damping
  // b x0^n added to the mode. |k + k_c - m w^2 + j w (c + c_c)|: force amplitude per metre of
  // response at angular frequency w.
  double dynamic_stiffness(double omega, const ContactLaw& law, double x0) const;
  // Undamped natural frequency of the mode in contact at x0 (higher than in free air).
  double contact_mode_hz(const ContactLaw& law, double x0) const;

 private:
  double mass_;
  double stiffness_;
  double damping_;
};

}  // namespace grindid::sim
