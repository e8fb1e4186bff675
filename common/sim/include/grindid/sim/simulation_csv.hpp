// Writes a simulation as the contact CSV the offline tool and the replay source read.
#pragma once

#include <string>
#include <vector>

#include "grindid/sim/simulation_config.hpp"

namespace grindid::sim {

// Header of the file: t,x_m,xdot,F_N,P_W,contact,h_true,b_true,n_true (SI units).
const std::vector<std::string>& simulation_csv_columns();

// Runs the whole simulation into path. Returns the number of data rows written.
// Throws std::runtime_error when the file cannot be written.
std::size_t write_simulation_csv(const SimulationConfig& config, const std::string& path);

}  // namespace grindid::sim
