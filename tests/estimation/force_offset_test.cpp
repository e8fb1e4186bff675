// A residual dynamometer offset on the simulated grinding cell (five Table-2 levels, estimates
// carried over): without estimate_force_offset a constant +0.5 N biases h by more than 1 % at
// every level; with it h is within 0.5 % and b within the usual 10 %, and the estimated offset
// is the true one. A slowly drifting offset (0 to 0.5 N over the run) is followed.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "algorithm_params.hpp"
#include "contact_signal.hpp"
#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::estimation::testing {
namespace {

struct Segment {
  std::vector<Estimate> estimates;
  Truth truth;
  double true_offset_n = 0.0;  // at the segment's last sample
};

// Runs the n = 1 simulator with offset(t) added to every measured force.
std::map<int, Segment> run_with_offset(const std::string& algorithm, bool estimate_offset,
                                       const std::function<double(double)>& offset) {
  sim::SimulationConfig sim_config;
  sim::GrindingSimulator simulator(sim_config);
  EstimatorConfig config = config_for(algorithm, 1.0);
  config.estimate_force_offset = estimate_offset;
  auto estimator = make_estimator(config);
  std::map<int, Segment> segments;
  while (auto s = simulator.next()) {
    const double f0 = offset(s->time_s);
    const Estimate e =
        estimator->update({s->time_s, s->penetration_m, s->velocity_mps, s->force_n + f0});
    if (s->segment < 0) continue;
    auto& segment = segments[s->segment];
    segment.estimates.push_back(e);
    segment.truth = {s->true_stiffness, s->true_damping, s->true_exponent};
    segment.true_offset_n = f0;
  }
  EXPECT_EQ(segments.size(), sim_config.levels.size());
  // Without the option the biased fit of rls has needed covariance repairs; with it none.
  if (estimate_offset) {
    EXPECT_EQ(estimator->counters().repaired, 0u);
  }
  return segments;
}

double settled_offset(const Segment& segment) {
  const auto& e = segment.estimates;
  const std::size_t from = e.size() - e.size() / 5;
  double sum = 0.0;
  for (std::size_t i = from; i < e.size(); ++i) sum += e[i].force_offset_n;
  return sum / static_cast<double>(e.size() - from);
}

class ForceOffset : public ::testing::TestWithParam<std::string> {};

TEST_P(ForceOffset, ConstantOffsetBiasesStiffnessWithoutTheOption) {
  const auto segments = run_with_offset(GetParam(), false, [](double) { return 0.5; });
  for (const auto& [index, segment] : segments) {
    const Estimate settled = settled_mean(segment.estimates, 0, segment.estimates.size());
    const double bias = relative_error(settled.stiffness, segment.truth.stiffness);
    EXPECT_GT(bias, 0.01) << "segment " << index << ": h " << settled.stiffness;
    EXPECT_EQ(segment.estimates.back().force_offset_n, 0.0);
  }
}

TEST_P(ForceOffset, ConstantOffsetIsEstimatedAndStiffnessIsUnbiased) {
  const auto segments = run_with_offset(GetParam(), true, [](double) { return 0.5; });
  for (const auto& [index, segment] : segments) {
    const Estimate settled = settled_mean(segment.estimates, 0, segment.estimates.size());
    EXPECT_LT(relative_error(settled.stiffness, segment.truth.stiffness), 0.005)
        << "segment " << index << ": h " << settled.stiffness;
    EXPECT_LT(relative_error(settled.damping, segment.truth.damping), 0.10)
        << "segment " << index << ": b " << settled.damping;
    EXPECT_NEAR(settled_offset(segment), 0.5, 0.1) << "segment " << index;
    EXPECT_GT(segment.estimates.back().force_offset_sd, 0.0);
  }
}

TEST_P(ForceOffset, DriftingOffsetIsFollowed) {
  // 0 -> 0.5 N over the five passes (~65 s).
  const auto ramp = [](double t) { return 0.5 * std::min(t / 65.0, 1.0); };
  const auto segments = run_with_offset(GetParam(), true, ramp);
  for (const auto& [index, segment] : segments) {
    const Estimate settled = settled_mean(segment.estimates, 0, segment.estimates.size());
    EXPECT_LT(relative_error(settled.stiffness, segment.truth.stiffness), 0.005)
        << "segment " << index << ": h " << settled.stiffness;
    EXPECT_LT(relative_error(settled.damping, segment.truth.damping), 0.10)
        << "segment " << index << ": b " << settled.damping;
    EXPECT_NEAR(segment.estimates.back().force_offset_n, segment.true_offset_n, 0.1)
        << "segment " << index;
  }
}

INSTANTIATE_TEST_SUITE_P(OffsetCapableAlgorithms, ForceOffset,
                         ::testing::Values("ukf", "ukf-n", "rls"), algorithm_name);

}  // namespace
}  // namespace grindid::estimation::testing
