// Every estimator against the information limit of the data: on 20 seeds x 5 power levels x
// n in {1, 1.5} of the simulator, each segment's settled h, b (and n where estimated; the
// settled value as grindid_analysis reads it for the offline table, summary and report) must lie
// within 2 sd of the batch least-squares fit (grindid/analysis/batch_fit.hpp) from the truth, and
// the estimator's own reported sd must cover its error (|error| < 3 reported sd), each in >= 95 %
// of the segments. The fractions are printed.
// The batch fit is itself the limit: an efficient estimator lands within 2 of its sd in 95.4 %
// of segments on average, and on these 200 segments the batch fit itself does so for b in
// 94.5 % only (189; the expectation is ~191 +- 3). Where the batch fit falls short of 95 %,
// the estimator must be within 2 points (4 segments) of the batch fit's own fraction instead:
// no estimator can beat the data, and the test should fail when one loses information, not
// when the noise realisation is unkind to everybody.
// GRINDID_INFORMATION_LIMIT_SEEDS=K runs K seeds instead of 20 (a longer measurement of the
// same fractions; the suite uses the default).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "contact_signal.hpp"
#include "grindid/analysis/batch_fit.hpp"
#include "grindid/analysis/settled.hpp"
#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::estimation::testing {
namespace {

using analysis::batch_fit;
using analysis::BatchFit;

struct Tally {
  int segments = 0;
  int within_batch[3] = {0, 0, 0};  // h, b, n
  int covered_by_own[3] = {0, 0, 0};
  int batch_itself[3] = {0, 0, 0};  // the batch fit within 2 of its own sd
};

void count(Tally& t, int k, double error, double batch_error, double batch_sd, double own_sd) {
  if (std::abs(error) < 2.0 * batch_sd) ++t.within_batch[k];
  if (std::abs(error) < 3.0 * own_sd) ++t.covered_by_own[k];
  if (std::abs(batch_error) < 2.0 * batch_sd) ++t.batch_itself[k];
}

std::uint64_t seeds() {
  const char* text = std::getenv("GRINDID_INFORMATION_LIMIT_SEEDS");
  const long long value = text != nullptr ? std::atoll(text) : 0;
  return value > 0 ? static_cast<std::uint64_t>(value) : 20;
}

TEST(InformationLimit, EveryEstimatorIsWithinTwoBatchSdAndCoveredByItsOwnSd) {
  const std::vector<std::string> algorithms = {"ukf", "ukf-n", "rls", "rls-log"};
  std::map<std::string, Tally> tallies;
  for (const double n : {1.0, 1.5}) {
    for (std::uint64_t seed = 1; seed <= seeds(); ++seed) {
      sim::SimulationConfig sim_config;
      sim_config.exponent = n;
      sim_config.seed = seed;
      sim::GrindingSimulator simulator(sim_config);
      std::vector<std::unique_ptr<Estimator>> estimators;
      for (const auto& a : algorithms) estimators.push_back(make_estimator(config_for(a, n)));
      std::map<int, std::vector<ContactMeasurement>> data;
      std::map<int, std::vector<std::vector<analysis::SeriesPoint>>> traces;
      std::map<int, Truth> truths;
      while (auto s = simulator.next()) {
        const ContactMeasurement m{s->time_s, s->penetration_m, s->velocity_mps, s->force_n};
        std::vector<Estimate> row;
        for (auto& e : estimators) row.push_back(e->update(m));
        if (s->segment < 0) continue;
        auto& trace = traces[s->segment];
        trace.resize(algorithms.size());
        for (std::size_t a = 0; a < algorithms.size(); ++a) {
          trace[a].push_back({s->time_s, s->power_w, true, row[a]});
        }
        truths[s->segment] = {s->true_stiffness, s->true_damping, s->true_exponent};
        if (row[0].flags & kUpdated) data[s->segment].push_back(m);
      }
      for (const auto& [index, trace] : traces) {
        const Truth& truth = truths[index];
        const BatchFit free_n = batch_fit(data[index], true, n);
        const BatchFit fixed_n = batch_fit(data[index], false, n);
        for (std::size_t a = 0; a < algorithms.size(); ++a) {
          const bool with_n = estimates_exponent(algorithms[a]);
          const BatchFit& batch = with_n ? free_n : fixed_n;
          // The analysis' settled rule, as the offline table, summary and report read it.
          const auto summaries = analysis::settled_by_segment(trace[a]);
          ASSERT_EQ(summaries.size(), 1u);
          const analysis::SegmentSummary& settled = summaries[0];
          const Estimate& own = trace[a].back().estimate;
          Tally& t = tallies[algorithms[a]];
          ++t.segments;
          count(t, 0, settled.stiffness_mean - truth.stiffness, batch.stiffness - truth.stiffness,
                batch.stiffness_sd, own.stiffness_sd);
          count(t, 1, settled.damping_mean - truth.damping, batch.damping - truth.damping,
                batch.damping_sd, own.damping_sd);
          if (with_n) {
            count(t, 2, settled.exponent_mean - truth.exponent, batch.exponent - truth.exponent,
                  batch.exponent_sd, own.exponent_sd);
          }
        }
      }
    }
  }
  for (const auto& a : algorithms) {
    const Tally& t = tallies[a];
    const double total = t.segments;
    const int parameters = estimates_exponent(a) ? 3 : 2;
    const char* names[] = {"h", "b", "n"};
    for (int k = 0; k < parameters; ++k) {
      const double within = t.within_batch[k] / total;
      const double covered = t.covered_by_own[k] / total;
      const double limit = t.batch_itself[k] / total;
      std::printf(
          "%-8s %s: within 2 batch sd %5.1f %% (the batch fit itself %5.1f %%), |err| < 3 own sd "
          "%5.1f %% (%d segments)\n",
          a.c_str(), names[k], 100 * within, 100 * limit, 100 * covered, t.segments);
      EXPECT_GE(within, std::min(0.95, limit - 0.02)) << a << " " << names[k];
      EXPECT_GE(covered, 0.95) << a << " " << names[k];
    }
  }
}

}  // namespace
}  // namespace grindid::estimation::testing
