#include "write_simulation.hpp"

#include <spdlog/spdlog.h>

#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/simulation_entry.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/sim/grinding_simulator.hpp"
#include "grindid/sim/simulation_csv.hpp"

namespace grindid::offline {

void write_simulation(const SimulationRequest& request) {
  sim::SimulationConfig config;
  if (!request.config_path.empty()) {
    const config::YamlDocument doc = config::YamlDocument::load(request.config_path);
    const config::MappingReader root(doc, doc.root(), "");
    config = config::parse_simulation(root.child("simulation"));
    root.reject_unknown_keys();
  }
  if (request.exponent) config.exponent = *request.exponent;
  if (request.seed) config.seed = *request.seed;
  if (request.contact_s) config.contact_s = *request.contact_s;
  if (request.sample_rate_hz) config.sample_rate_hz = *request.sample_rate_hz;
  if (request.flexible) config.flexible_manipulator = true;
  if (request.lead_in_s) config.lead_in_s = *request.lead_in_s;
  const sim::GrindingSimulator probe(config);  // validates the overridden values
  spdlog::info(
      "simulating {} power levels, n = {}, seed {}, {} x, {} channels: {} samples ({:.1f} s at "
      "{} Hz)",
      config.levels.size(), config.exponent, config.seed,
      config.flexible_manipulator ? "flexible-manipulator" : "prescribed",
      request.raw ? "raw sensor" : "clean", probe.total_samples(), probe.duration_s(),
      config.sample_rate_hz);
  const std::size_t rows = sim::write_simulation_csv(
      config, request.output_path,
      request.raw ? sim::SimulationCsvFormat::kRaw : sim::SimulationCsvFormat::kClean);
  spdlog::info("wrote {} rows to {}", rows, request.output_path);
}

}  // namespace grindid::offline
