// The bar of issue 2: on the simulated grinding cell (five power levels, Table 2 UKF truth,
// 10 s contact per level at 512 Hz, sensor noise), for n = 1 and n = 1.5, every estimator of
// configs/offline.yaml settles (mean of the last 20 % of each contact segment) within 1 % of h
// and 10 % of b, and ukf-n / rls-log within 1 % of n. The data go through the same path as
// grindid-offline: simulator CSV -> CSV reader -> estimators -> settled analysis.
// Fixed-n estimators (ukf, rls) are told the simulated n: their model assumes n known.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "grindid/analysis/settled_table.hpp"
#include "grindid/estimation/estimator.hpp"
#include "grindid/sim/simulation_csv.hpp"
#include "offline_config.hpp"
#include "offline_run.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::offline {
namespace {

using estimation::estimates_exponent;

void check_bar(double exponent) {
  sim::SimulationConfig simulation;
  simulation.exponent = exponent;
  const grindid::test::ScratchDir scratch("bar");
  const auto csv = scratch.path() / "bar.csv";
  sim::write_simulation_csv(simulation, csv.string());

  OfflineConfig config = load_offline_config(std::string(GRINDID_CONFIG_DIR) + "/offline.yaml");
  for (auto& estimator : config.estimators) {
    if (!estimates_exponent(estimator.algorithm)) estimator.exponent = exponent;
  }
  const RunResult result = run_offline(config, {csv.string(), ""});
  std::cout << "n = " << exponent << "\n" << analysis::format_settled_table(result.table);

  const auto& truth = result.table.truth;
  ASSERT_EQ(truth.size(), simulation.levels.size());
  for (std::size_t e = 0; e < result.table.estimators.size(); ++e) {
    const auto& lane = result.table.estimators[e];
    const std::string& algorithm = config.estimators[e].algorithm;
    ASSERT_EQ(lane.segments.size(), truth.size()) << lane.estimator_id;
    for (std::size_t s = 0; s < truth.size(); ++s) {
      const auto& got = lane.segments[s];
      const std::string where = lane.estimator_id + " n=" + std::to_string(exponent) + " " +
                                std::to_string(static_cast<int>(got.power_w)) + " W";
      EXPECT_NEAR(got.stiffness_mean, truth[s].stiffness, 0.01 * truth[s].stiffness) << where;
      EXPECT_NEAR(got.damping_mean, truth[s].damping, 0.10 * truth[s].damping) << where;
      if (estimates_exponent(algorithm)) {
        EXPECT_NEAR(got.exponent_mean, truth[s].exponent, 0.01 * truth[s].exponent) << where;
      }
    }
  }
}

TEST(Bar, EveryEstimatorSettlesOnTheTruthWithExponentOne) {
  check_bar(1.0);
}

TEST(Bar, EveryEstimatorSettlesOnTheTruthWithExponentOneAndAHalf) {
  check_bar(1.5);
}

}  // namespace
}  // namespace grindid::offline
