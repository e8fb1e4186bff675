// The Hunt-Crossley contact force model (paper eq. 1):
//   F = h x^n + b x^n x-dot      for x > 0, and F = 0 for x <= 0 (no contact).
// Units: x in m, x-dot in m/s, F in N, h in N/m^n, b in N*s/m^(n+1), n dimensionless.
#pragma once

#include <cmath>

namespace grindid::estimation {

// x^n, with the common exponents done without pow() (the update loops call this per sample).
inline double penetration_power(double x, double n) {
  if (n == 1.0) return x;
  if (n == 1.5) return x * std::sqrt(x);
  if (n == 2.0) return x * x;
  return std::pow(x, n);
}

// The model force; zero outside contact.
inline double hunt_crossley_force(double stiffness, double damping, double exponent,
                                  double penetration_m, double velocity_mps) {
  if (!(penetration_m > 0.0)) return 0.0;
  const double xn = penetration_power(penetration_m, exponent);
  return xn * (stiffness + damping * velocity_mps);
}

}  // namespace grindid::estimation
