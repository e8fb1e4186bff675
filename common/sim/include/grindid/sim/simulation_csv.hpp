// Writes a simulation as the contact CSV the offline tool and the replay source read.
#pragma once

#include <string>
#include <vector>

#include "grindid/sim/simulation_config.hpp"

namespace grindid::sim {

// Header of the file: t,x_m,xdot,F_N,P_W,contact,h_true,b_true,n_true (SI units).
const std::vector<std::string>& simulation_csv_columns();

// Header of the raw-channel file, as a rig records it (plus the truth of a simulation):
//   t            s
//   ax_g ay_g az_g   acceleration of the tool along the sensor axes, g (9.80665 m/s^2)
//   gauge_um     depth gauge (penetration through its lag), micrometres
//   Fx_N Fy_N Fz_N   dynamometer axes, N, each with its drifting offset
//   P_W          power set-point
//   h_true b_true n_true   truth
// With the default sensor_normal [0, 0, 1], az_g and Fz_N are the normal channels.
const std::vector<std::string>& raw_simulation_csv_columns();

enum class SimulationCsvFormat {
  kClean,  // x, x-dot, F as the estimators take them (simulation_csv_columns)
  kRaw,    // the raw sensor channels (raw_simulation_csv_columns)
};

// Runs the whole simulation into path. Returns the number of data rows written.
// Throws std::runtime_error when the file cannot be written.
std::size_t write_simulation_csv(const SimulationConfig& config, const std::string& path,
                                 SimulationCsvFormat format = SimulationCsvFormat::kClean);

}  // namespace grindid::sim
