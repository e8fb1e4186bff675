// The simulator's configuration from YAML. Every key is optional and defaults to
// sim::SimulationConfig's value; keys are the SimulationConfig field names:
//   simulation:
//     exponent: 1.5
//     contact_s: 10
//     seed: 7
//     levels:
//       - {power_w: 500, stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
#pragma once

#include "grindid/config/mapping_reader.hpp"
#include "grindid/sim/simulation_config.hpp"

namespace grindid::config {

// Validated with sim::validate_simulation; its complaint is reported at the named key's line.
sim::SimulationConfig parse_simulation(const MappingReader& simulation);

}  // namespace grindid::config
