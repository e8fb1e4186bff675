#include <gtest/gtest.h>

#include "grindid/sim/grinding_simulator.hpp"
#include "sim_test_support.hpp"

namespace grindid::sim {
namespace {

SimulationConfig short_run(std::uint64_t seed) {
  SimulationConfig config;
  config.contact_s = 1.0;
  config.seed = seed;
  return config;
}

TEST(SimulatorDeterminism, SameSeedGivesIdenticalSamples) {
  const auto a = test::run_all(short_run(7));
  const auto b = test::run_all(short_run(7));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].force_n, b[i].force_n) << "sample " << i;
    ASSERT_EQ(a[i].penetration_m, b[i].penetration_m) << "sample " << i;
    ASSERT_EQ(a[i].velocity_mps, b[i].velocity_mps) << "sample " << i;
    ASSERT_EQ(a[i].in_contact, b[i].in_contact) << "sample " << i;
  }
}

TEST(SimulatorDeterminism, OtherSeedGivesOtherNoiseAndPhases) {
  const auto a = test::run_all(short_run(7));
  const auto b = test::run_all(short_run(8));
  ASSERT_EQ(a.size(), b.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += a[i].force_n != b[i].force_n ? 1 : 0;
  EXPECT_GT(differing, a.size() * 9 / 10);
}

TEST(SimulatorDeterminism, StopsAfterTotalSamples) {
  GrindingSimulator simulator(short_run(1));
  std::uint64_t count = 0;
  while (simulator.next()) ++count;
  EXPECT_EQ(count, simulator.total_samples());
  EXPECT_FALSE(simulator.next().has_value());
  EXPECT_NEAR(simulator.duration_s(), 5 * (1.0 + 0.5 + 1.0 + 0.5 + 1.0), 1e-9);
}

}  // namespace
}  // namespace grindid::sim
