// The default tuning against the project's grinding simulator: every estimator's settled
// estimate (mean of the last 20 % of each contact segment) within 1 % of h, 10 % of b, and
// 1 % of n where n is estimated, for n = 1 and n = 1.5, estimates carried over between levels.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "algorithm_params.hpp"
#include "contact_signal.hpp"
#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::estimation::testing {
namespace {

class SimulatorBar : public ::testing::TestWithParam<AlgorithmAndExponent> {};

TEST_P(SimulatorBar, DefaultTuningMeetsTheBarOnEverySegment) {
  const auto& [algorithm, n] = GetParam();
  sim::SimulationConfig sim_config;
  sim_config.exponent = n;
  sim::GrindingSimulator simulator(sim_config);
  auto estimator = make_estimator(config_for(algorithm, n));

  struct Segment {
    std::vector<Estimate> estimates;
    Truth truth;
  };
  std::map<int, Segment> segments;
  while (auto s = simulator.next()) {
    const Estimate e =
        estimator->update({s->time_s, s->penetration_m, s->velocity_mps, s->force_n});
    if (s->segment < 0) continue;
    auto& segment = segments[s->segment];
    segment.estimates.push_back(e);
    segment.truth = {s->true_stiffness, s->true_damping, s->true_exponent};
  }
  ASSERT_EQ(segments.size(), sim_config.levels.size());
  for (const auto& [index, segment] : segments) {
    const Estimate settled = settled_mean(segment.estimates, 0, segment.estimates.size());
    EXPECT_LT(relative_error(settled.stiffness, segment.truth.stiffness), 0.01)
        << "segment " << index << ": h " << settled.stiffness;
    EXPECT_LT(relative_error(settled.damping, segment.truth.damping), 0.10)
        << "segment " << index << ": b " << settled.damping;
    EXPECT_LT(relative_error(settled.exponent, segment.truth.exponent), 0.01)
        << "segment " << index << ": n " << settled.exponent;
  }
  EXPECT_EQ(estimator->counters().repaired, 0u);
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, SimulatorBar, every_algorithm_at_both_exponents(),
                         algorithm_and_exponent_name);

}  // namespace
}  // namespace grindid::estimation::testing
