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

std::size_t write_simulation_csv(const SimulationConfig& config, const std::string& path) {
  GrindingSimulator simulator(config);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!file) {
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  }
  const auto& columns = simulation_csv_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    std::fprintf(file.get(), "%s%s", i ? "," : "", columns[i].c_str());
  }
  std::fputc('\n', file.get());
  std::size_t rows = 0;
  while (const auto s = simulator.next()) {
    // %.12g keeps sample times exact (k/512) and the noise resolved.
    std::fprintf(file.get(), "%.12g,%.10g,%.10g,%.10g,%.10g,%d,%.10g,%.10g,%.10g\n", s->time_s,
                 s->penetration_m, s->velocity_mps, s->force_n, s->power_w, s->in_contact ? 1 : 0,
                 s->true_stiffness, s->true_damping, s->true_exponent);
    ++rows;
  }
  const bool write_failed = std::ferror(file.get()) != 0;
  if (std::fclose(file.release()) != 0 || write_failed) {
    throw std::runtime_error("error while writing '" + path + "'");
  }
  return rows;
}

}  // namespace grindid::sim
