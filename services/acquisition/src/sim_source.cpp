#include "sim_source.hpp"

#include <utility>

namespace grindid::acquisition {

SimSource::SimSource(sim::SimulationConfig config) : simulator_(std::move(config)) {}

std::optional<SourceSample> SimSource::next() {
  const auto sample = simulator_.next();
  if (!sample) return std::nullopt;
  SourceSample out;
  out.time_s = sample->time_s;
  out.penetration_m = sample->penetration_m;
  out.velocity_mps = sample->velocity_mps;
  out.force_n = sample->force_n;
  out.power_w = sample->power_w;
  out.in_contact = sample->in_contact;
  out.segment = sample->segment;
  out.true_stiffness = sample->true_stiffness;
  out.true_damping = sample->true_damping;
  out.true_exponent = sample->true_exponent;
  return out;
}

std::string SimSource::default_source_id() const {
  return "sim-" + std::to_string(simulator_.config().seed);
}

std::optional<std::uint64_t> SimSource::total_samples() const {
  return simulator_.total_samples();
}

}  // namespace grindid::acquisition
