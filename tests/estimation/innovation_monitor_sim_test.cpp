// The innovation monitors on the project's five-level grinding simulation, where the model and
// the default force_noise_sd are right: no alarm at all, for every algorithm at n = 1 and 1.5,
// seeds 1-5 (level changes, contact onsets and ramps included). The flagged fractions are
// printed.
#include <gtest/gtest.h>

#include <cstdio>

#include "algorithm_params.hpp"
#include "contact_signal.hpp"
#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::estimation::testing {
namespace {

class InnovationMonitorsOnTheSimulator : public ::testing::TestWithParam<AlgorithmAndExponent> {};

TEST_P(InnovationMonitorsOnTheSimulator, NeverAlarm) {
  const auto& [algorithm, n] = GetParam();
  std::uint64_t in_contact = 0, nis_high = 0, correlated = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    sim::SimulationConfig sim_config;
    sim_config.exponent = n;
    sim_config.seed = seed;
    sim::GrindingSimulator simulator(sim_config);
    auto estimator = make_estimator(config_for(algorithm, n));
    while (auto s = simulator.next()) {
      const Estimate e =
          estimator->update({s->time_s, s->penetration_m, s->velocity_mps, s->force_n});
      if (s->segment < 0) continue;
      ++in_contact;
      nis_high += (e.flags & kNisHigh) ? 1 : 0;
      correlated += (e.flags & kCorrelated) ? 1 : 0;
    }
    EXPECT_EQ(estimator->counters().nis_alarms, 0u) << "seed " << seed;
    EXPECT_EQ(estimator->counters().correlation_alarms, 0u) << "seed " << seed;
  }
  std::printf("%-7s n=%.1f: %llu in-contact samples, nis_high %llu, correlated %llu\n",
              algorithm.c_str(), n, static_cast<unsigned long long>(in_contact),
              static_cast<unsigned long long>(nis_high),
              static_cast<unsigned long long>(correlated));
  EXPECT_EQ(nis_high, 0u);
  EXPECT_EQ(correlated, 0u);
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, InnovationMonitorsOnTheSimulator,
                         every_algorithm_at_both_exponents(), algorithm_and_exponent_name);

}  // namespace
}  // namespace grindid::estimation::testing
