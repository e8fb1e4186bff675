// ukf-n on an n = 1.5 recording whose h and b are >= 30x away from the default initial values
// (h ~ 5e5-7e5 N/m^1.5, b ~ 7e3-1.2e4 N*s/m^2.5, x ~ 1 mm, wheel and 17 Hz vibration): the
// settled b must be unbiased and covered by the filter's own sd, as a batch fit of the same
// data is.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "contact_signal.hpp"
#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::estimation::testing {
namespace {

sim::SimulationConfig stiff_exponent_recording(std::uint64_t seed) {
  sim::SimulationConfig c;
  c.exponent = 1.5;
  c.robot_mode_hz = 17.0;
  c.seed = seed;
  const double x0 = 1.0e-3;
  const double h[] = {5.0e5, 5.5e5, 6.0e5, 6.5e5, 7.0e5};
  const double b[] = {7.0e3, 8.1e3, 9.3e3, 1.05e4, 1.2e4};
  const double p[] = {500.0, 1500.0, 2000.0, 2500.0, 3000.0};
  c.levels.clear();
  for (int i = 0; i < 5; ++i) c.levels.push_back({p[i], h[i], b[i], h[i] * std::pow(x0, 1.5)});
  return c;
}

struct Settled {
  Estimate mean;
  Estimate last;
  Truth truth;
};

std::vector<Settled> run_segments(const std::string& algorithm, std::uint64_t seed) {
  sim::GrindingSimulator simulator(stiff_exponent_recording(seed));
  auto estimator = make_estimator(config_for(algorithm, 1.5));
  std::map<int, std::vector<Estimate>> estimates;
  std::map<int, Truth> truths;
  while (auto s = simulator.next()) {
    const Estimate e =
        estimator->update({s->time_s, s->penetration_m, s->velocity_mps, s->force_n});
    if (s->segment < 0) continue;
    estimates[s->segment].push_back(e);
    truths[s->segment] = {s->true_stiffness, s->true_damping, s->true_exponent};
  }
  std::vector<Settled> out;
  for (const auto& [index, list] : estimates) {
    out.push_back({settled_mean(list, 0, list.size()), list.back(), truths[index]});
  }
  return out;
}

// The reference is ukf given the true n: it sees the same data, so where ukf-n's b differs
// from it by more than ukf-n's own sd, ukf-n has lost information the data hold (at the
// absolute random walks, b lagged the rising levels: -7 % at 2000 W with a 2 % sd).
TEST(ExponentBias, UkfNSettlesWhereUkfWithTheTrueExponentDoesAtOneAndAHalf) {
  for (std::uint64_t seed : {3u, 4u}) {
    const auto estimated = run_segments("ukf-n", seed);
    const auto reference = run_segments("ukf", seed);
    ASSERT_EQ(estimated.size(), 5u);
    ASSERT_EQ(reference.size(), 5u);
    for (std::size_t i = 0; i < estimated.size(); ++i) {
      const auto& s = estimated[i];
      const std::string where = "seed " + std::to_string(seed) + " segment " + std::to_string(i);
      EXPECT_GT(s.truth.stiffness, 30.0 * EstimatorConfig{}.initial_stiffness);
      EXPECT_GT(s.truth.damping, 30.0 * EstimatorConfig{}.initial_damping);
      EXPECT_LT(relative_error(s.mean.stiffness, s.truth.stiffness), 0.005) << where;
      EXPECT_LT(relative_error(s.mean.exponent, s.truth.exponent), 0.005) << where;
      EXPECT_LT(std::abs(s.mean.damping - reference[i].mean.damping), 1.5 * s.last.damping_sd)
          << where << ": b " << s.mean.damping << " (sd " << s.last.damping_sd << "), ukf "
          << reference[i].mean.damping << ", truth " << s.truth.damping;
    }
  }
}

}  // namespace
}  // namespace grindid::estimation::testing
