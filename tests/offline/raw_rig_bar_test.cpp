// The bar on raw rig recordings: the flexible-manipulator simulation of the five power levels
// written as a rig records it (normal acceleration in g, a 5 Hz depth gauge in um, a
// dynamometer in N with a few N of drifting offset; no penetration or velocity column), read
// with configs/offline.yaml whose input is replaced by configs/offline-rig.yaml's (roles time,
// force, acceleration, displacement, power, truth; force_offset auto; contact release
// hysteresis). The recording starts with 4 s of free air. Every estimator settles
// within 1 % of h (and of n where estimated) and 25 % of b, for n = 1 and n = 1.5, at 512 Hz and
// at 2048 Hz decimated to 512 Hz. Fixed-n estimators are told n, as in bar_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "grindid/analysis/settled_table.hpp"
#include "grindid/estimation/estimator.hpp"
#include "grindid/sim/simulation_csv.hpp"
#include "offline_config.hpp"
#include "offline_run.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::offline {
namespace {

using estimation::estimates_exponent;

const std::string kConfigDir = GRINDID_CONFIG_DIR;

std::string text_from(const std::string& path, const std::string& marker) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  const auto at = all.find(marker);
  return at == std::string::npos ? std::string() : all.substr(at);
}

// offline.yaml with the rig's input: what a user gets by mapping the raw columns.
OfflineConfig rig_config(double exponent, double sensor_rate_hz) {
  OfflineConfig config = load_offline_config(kConfigDir + "/offline.yaml");
  config.input = load_offline_config(kConfigDir + "/offline-rig.yaml").input;
  // The rig file's `output_rate_hz` (0: the input rate), set as a user would for a fast sensor.
  if (sensor_rate_hz > 512.0) config.input.preprocess.output_rate_hz = 512.0;
  for (auto& estimator : config.estimators) {
    if (!estimates_exponent(estimator.algorithm)) estimator.exponent = exponent;
  }
  return config;
}

enum class Motion { kFlexible, kPrescribed };

void check_raw_bar(double exponent, double sensor_rate_hz, Motion motion = Motion::kFlexible) {
  sim::SimulationConfig simulation;
  simulation.flexible_manipulator = motion == Motion::kFlexible;
  simulation.exponent = exponent;
  simulation.sample_rate_hz = sensor_rate_hz;
  simulation.lead_in_s = 4.0;  // the recording starts in free air, as a rig's does
  if (exponent != 1.0) simulation.levels = sim::exponent_1_5_levels();
  const grindid::test::ScratchDir scratch("raw-bar");
  const auto csv = scratch.path() / "rig.csv";
  sim::write_simulation_csv(simulation, csv.string(), sim::SimulationCsvFormat::kRaw);

  const OfflineConfig config = rig_config(exponent, sensor_rate_hz);
  const RunResult result = run_offline(config, {csv.string(), ""});
  std::cout << "raw rig, n = " << exponent << ", " << sensor_rate_hz << " Hz\n"
            << analysis::format_settled_table(result.table);

  const auto& truth = result.table.truth;
  ASSERT_EQ(truth.size(), simulation.levels.size()) << "one contact segment per power level";
  for (std::size_t e = 0; e < result.table.estimators.size(); ++e) {
    const auto& lane = result.table.estimators[e];
    const std::string& algorithm = config.estimators[e].algorithm;
    ASSERT_EQ(lane.segments.size(), truth.size()) << lane.estimator_id;
    for (std::size_t s = 0; s < truth.size(); ++s) {
      const auto& got = lane.segments[s];
      const double h_error = 100.0 * (got.stiffness_mean / truth[s].stiffness - 1.0);
      const double b_error = 100.0 * (got.damping_mean / truth[s].damping - 1.0);
      const double n_error = 100.0 * (got.exponent_mean / truth[s].exponent - 1.0);
      const std::string where = lane.estimator_id + " n=" + std::to_string(exponent) + " " +
                                std::to_string(static_cast<int>(sensor_rate_hz)) + " Hz " +
                                std::to_string(static_cast<int>(got.power_w)) + " W";
      // One greppable line per cell: the measured bar table.
      std::printf("BAR %-8s n=%.1f %4d Hz %4d W  h %+7.3f %%  b %+7.2f %%  n %+7.3f %%\n",
                  lane.estimator_id.c_str(), exponent, static_cast<int>(sensor_rate_hz),
                  static_cast<int>(got.power_w), h_error, b_error, n_error);
      EXPECT_LT(std::abs(h_error), 1.0) << where;
      EXPECT_LT(std::abs(b_error), 25.0) << where;
      if (estimates_exponent(algorithm)) {
        EXPECT_LT(std::abs(n_error), 1.0) << where;
      }
    }
  }
}

TEST(RawRigConfig, UsesOnlyRawRolesAndTheOfflineEstimators) {
  const OfflineConfig rig = load_offline_config(kConfigDir + "/offline-rig.yaml");
  EXPECT_FALSE(rig.input.penetration.has_value());
  EXPECT_FALSE(rig.input.velocity.has_value());
  EXPECT_FALSE(rig.input.in_contact.has_value());
  EXPECT_TRUE(rig.input.acceleration.has_value());
  EXPECT_TRUE(rig.input.displacement.has_value());
  EXPECT_TRUE(rig.input.force.has_value());
  EXPECT_EQ(rig.input.preprocess.force_offset.mode, preprocess::ForceOffset::Mode::kAuto);
  // The rig file repeats offline.yaml's estimator, output, analysis and run sections verbatim.
  const std::string marker = "# One entry per estimator instance.";
  const std::string base = text_from(kConfigDir + "/offline.yaml", marker);
  ASSERT_FALSE(base.empty());
  EXPECT_EQ(text_from(kConfigDir + "/offline-rig.yaml", marker), base);
}

TEST(RawRigBar, ExponentOneAt512Hz) {
  check_raw_bar(1.0, 512.0);
}

TEST(RawRigBar, ExponentOneAndAHalfAt512Hz) {
  check_raw_bar(1.5, 512.0);
}

// The simulator's prescribed penetration (its default) ramps in and out faster than the
// flexible tool does: the fused motion is least accurate there, which once made rls's damping
// wander by tens of percent when its change detector reopened the covariance (rls: all of P
// scaled; rls-log: every variance grown alike, b/h's too).
TEST(RawRigBar, ExponentOnePrescribedMotion) {
  check_raw_bar(1.0, 512.0, Motion::kPrescribed);
}

TEST(RawRigBar, ExponentOneAndAHalfPrescribedMotion) {
  check_raw_bar(1.5, 512.0, Motion::kPrescribed);
}

TEST(RawRigBar, ExponentOneAt2048HzDecimatedTo512Hz) {
  check_raw_bar(1.0, 2048.0);
}

TEST(RawRigBar, ExponentOneAndAHalfAt2048HzDecimatedTo512Hz) {
  check_raw_bar(1.5, 2048.0);
}

}  // namespace
}  // namespace grindid::offline
