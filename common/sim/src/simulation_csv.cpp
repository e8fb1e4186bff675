#include "grindid/sim/simulation_csv.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::sim {

const std::vector<std::string>& simulation_csv_columns() {
  static const std::vector<std::string> columns = {"t",       "x_m",    "xdot",   "F_N",   "P_W",
                                                   "contact", "h_true", "b_true", "n_true"};
  return columns;
}

const std::vector<std::string>& raw_simulation_csv_columns() {
  static const std::vector<std::string> columns = {"t",        "ax_g",   "ay_g",   "az_g",
                                                   "gauge_um", "Fx_N",   "Fy_N",   "Fz_N",
                                                   "P_W",      "h_true", "b_true", "n_true"};
  return columns;
}

namespace {

constexpr double kStandardGravity = 9.80665;

void write_row(std::FILE* file, const SimSample& s, SimulationCsvFormat format) {
  if (format == SimulationCsvFormat::kClean) {
    // %.12g keeps sample times exact (k/512) and the noise resolved.
    std::fprintf(file, "%.12g,%.10g,%.10g,%.10g,%.10g,%d,%.10g,%.10g,%.10g\n", s.time_s,
                 s.penetration_m, s.velocity_mps, s.force_n, s.power_w, s.in_contact ? 1 : 0,
                 s.true_stiffness, s.true_damping, s.true_exponent);
    return;
  }
  const auto& a = s.raw.acceleration_mps2;
  const auto& f = s.raw.force_n;
  // %.15g: sample times stay exact at any sensor rate (k/2048 needs 13 digits).
  std::fprintf(file, "%.15g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
               s.time_s, a[0] / kStandardGravity, a[1] / kStandardGravity, a[2] / kStandardGravity,
               s.raw.gauge_m * 1.0e6, f[0], f[1], f[2], s.power_w, s.true_stiffness, s.true_damping,
               s.true_exponent);
}

}  // namespace

std::size_t write_simulation_csv(const SimulationConfig& config, const std::string& path,
                                 SimulationCsvFormat format) {
  GrindingSimulator simulator(config);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!file) {
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  }
  const auto& columns = format == SimulationCsvFormat::kClean ? simulation_csv_columns()
                                                              : raw_simulation_csv_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    std::fprintf(file.get(), "%s%s", i ? "," : "", columns[i].c_str());
  }
  std::fputc('\n', file.get());
  std::size_t rows = 0;
  while (const auto s = simulator.next()) {
    write_row(file.get(), *s, format);
    ++rows;
  }
  const bool write_failed = std::ferror(file.get()) != 0;
  if (std::fclose(file.release()) != 0 || write_failed) {
    throw std::runtime_error("error while writing '" + path + "'");
  }
  return rows;
}

}  // namespace grindid::sim
