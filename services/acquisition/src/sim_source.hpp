// Samples from the grinding simulator (common/sim).
#pragma once

#include "grindid/sim/grinding_simulator.hpp"
#include "sample_source.hpp"

namespace grindid::acquisition {

class SimSource : public SampleSource {
 public:
  explicit SimSource(sim::SimulationConfig config);
  std::optional<SourceSample> next() override;
  std::string kind() const override { return "sim"; }
  std::string default_source_id() const override;
  std::optional<std::uint64_t> total_samples() const override;
  bool has_truth() const override { return true; }

 private:
  sim::GrindingSimulator simulator_;
};

}  // namespace grindid::acquisition
