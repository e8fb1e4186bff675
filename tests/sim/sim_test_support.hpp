// Small helpers shared by the simulator tests.
#pragma once

#include <vector>

#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::sim::test {

inline std::vector<SimSample> run_all(const SimulationConfig& config) {
  GrindingSimulator simulator(config);
  std::vector<SimSample> samples;
  while (auto s = simulator.next()) samples.push_back(*s);
  return samples;
}

inline SimulationConfig noiseless(SimulationConfig config) {
  config.force_noise_sd_n = 0.0;
  config.penetration_noise_sd_m = 0.0;
  config.velocity_noise_sd_mps = 0.0;
  return config;
}

}  // namespace grindid::sim::test
