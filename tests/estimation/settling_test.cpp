// Settling after a contact onset (each pass of the simulator starts a new power level): the
// time from the first in-contact sample after which the estimate stays within the band until
// the end of the segment; h within 1 % in <= 0.5 s, b within 5 % in <= 3 s. The measured times
// are printed (the README's table).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "algorithm_params.hpp"
#include "contact_signal.hpp"
#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::estimation::testing {
namespace {

struct Trace {
  std::vector<double> time_s;
  std::vector<double> stiffness;
  std::vector<double> damping;
  Truth truth;
};

// Seconds from the segment's first sample until the value stays within `band` of the truth;
// the whole segment length (never settled) when even the last value is outside.
double settling_time(const std::vector<double>& time_s, const std::vector<double>& value,
                     double truth, double band) {
  std::size_t first_inside = value.size();
  for (std::size_t i = value.size(); i-- > 0;) {
    if (!(relative_error(value[i], truth) < band)) break;
    first_inside = i;
  }
  if (first_inside == value.size()) return time_s.back() - time_s.front();
  return time_s[first_inside] - time_s.front();
}

class Settling : public ::testing::TestWithParam<AlgorithmAndExponent> {};

TEST_P(Settling, AfterEachContactOnsetHSettlesInHalfASecondAndBInThree) {
  const auto& [algorithm, n] = GetParam();
  sim::SimulationConfig sim_config;
  sim_config.exponent = n;
  sim::GrindingSimulator simulator(sim_config);
  auto estimator = make_estimator(config_for(algorithm, n));
  std::map<int, Trace> segments;
  while (auto s = simulator.next()) {
    const Estimate e =
        estimator->update({s->time_s, s->penetration_m, s->velocity_mps, s->force_n});
    if (s->segment < 0) continue;
    auto& trace = segments[s->segment];
    trace.time_s.push_back(s->time_s);
    trace.stiffness.push_back(e.stiffness);
    trace.damping.push_back(e.damping);
    trace.truth = {s->true_stiffness, s->true_damping, s->true_exponent};
  }
  ASSERT_EQ(segments.size(), sim_config.levels.size());
  for (const auto& [index, trace] : segments) {
    const double h_s = settling_time(trace.time_s, trace.stiffness, trace.truth.stiffness, 0.01);
    const double b_s = settling_time(trace.time_s, trace.damping, trace.truth.damping, 0.05);
    std::printf("settling %s n=%.1f %4.0f W: h %.3f s, b %.3f s\n", algorithm.c_str(), n,
                sim_config.levels[static_cast<std::size_t>(index)].power_w, h_s, b_s);
    if (index == 0) continue;  // the first contact starts from the default initial state
    EXPECT_LE(h_s, 0.5) << "segment " << index;
    EXPECT_LE(b_s, 3.0) << "segment " << index;
  }
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, Settling, every_algorithm_at_both_exponents(),
                         algorithm_and_exponent_name);

}  // namespace
}  // namespace grindid::estimation::testing
