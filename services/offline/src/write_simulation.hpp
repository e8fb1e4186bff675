// `grindid-offline --write-sim`: a simulated contact CSV for trying the tool and for tests.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace grindid::offline {

struct SimulationRequest {
  std::string output_path;
  std::string config_path;         // YAML with a `simulation:` mapping; empty: defaults
  std::optional<double> exponent;  // overrides
  std::optional<std::uint64_t> seed;
  std::optional<double> contact_s;
  std::optional<double> sample_rate_hz;  // the sensors' rate
  std::optional<double> lead_in_s;
  bool raw = false;       // raw sensor channels instead of x, x-dot, F
  bool flexible = false;  // flexible-manipulator dynamics instead of a prescribed x
};

// Throws config::ConfigError / std::invalid_argument / std::runtime_error.
void write_simulation(const SimulationRequest& request);

}  // namespace grindid::offline
