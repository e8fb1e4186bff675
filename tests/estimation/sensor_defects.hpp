// Sensor defects beyond white noise, applied to ContactSignal output (in place), for the
// model-mismatch tests: coloured force noise, a skew between the force and the motion channels,
// a quantised force channel and a force channel clipped at a rail. Deterministic per seed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "grindid/estimation/estimator.hpp"

namespace grindid::estimation::testing {

// Adds AR(1) noise e_k = phi e_{k-1} + w_k to every force, scaled so that its marginal sd is
// `marginal_sd` (w has sd marginal_sd sqrt(1 - phi^2)); e_0 is drawn from the stationary law.
// Generate the signal with force_noise_sd = 0 so this is the only force noise.
inline void add_ar1_force_noise(std::vector<ContactMeasurement>& data, double phi,
                                double marginal_sd, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double innovation_sd = marginal_sd * std::sqrt(1.0 - phi * phi);
  double e = marginal_sd * normal(rng);
  for (auto& m : data) {
    m.force_n += e;
    e = phi * e + innovation_sd * normal(rng);
  }
}

// The force channel `samples` samples late: the force recorded with motion sample k is the one
// of sample k - samples (the first ones repeat the first force).
inline void delay_force(std::vector<ContactMeasurement>& data, std::size_t samples) {
  if (samples == 0 || data.empty()) return;
  for (std::size_t k = data.size(); k-- > 0;) {
    data[k].force_n = data[k >= samples ? k - samples : 0].force_n;
  }
}

// The step of a `bits`-bit converter spanning [-range_n, range_n).
inline double quantisation_step(double range_n, int bits) {
  return 2.0 * range_n / std::ldexp(1.0, bits);
}

// Rounds every force to the converter's step (mid-tread), clipped to its codes.
inline void quantise_force(std::vector<ContactMeasurement>& data, double range_n, int bits) {
  const double step = quantisation_step(range_n, bits);
  const double lowest = -std::ldexp(1.0, bits - 1);
  const double highest = std::ldexp(1.0, bits - 1) - 1.0;
  for (auto& m : data) m.force_n = step * std::clamp(std::round(m.force_n / step), lowest, highest);
}

// The force channel clipped at +rail_n (the amplifier's or converter's positive rail).
inline void clip_force(std::vector<ContactMeasurement>& data, double rail_n) {
  for (auto& m : data) m.force_n = std::min(m.force_n, rail_n);
}

}  // namespace grindid::estimation::testing
