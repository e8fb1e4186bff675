// The advisor and the controller feed on the five-level simulation, with the estimators run in
// process: at the defaults only the levels above 2000 W are advised about; a 15 % step of h
// mid-contact is advised within 1 s; the feed is valid within 1 s of every contact onset; an
// estimator fed a corrupted force, or one with a wrong exponent, is advised about.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "grindid/advisor/advisor.hpp"
#include "grindid/advisor/contact_model_feed.hpp"
#include "grindid/estimation/estimator.hpp"
#include "grindid/sim/grinding_simulator.hpp"

namespace grindid::advisor {
namespace {

const StreamKey kStream{"sim-1", 42};

struct EstimatorSpec {
  std::string id;
  std::string algorithm;
  double exponent = 1.0;
  // Changes the force this estimator sees (a corrupted channel); identity by default.
  std::function<double(const sim::SimSample&)> force;
};

struct RunResult {
  std::vector<Advisory> advisories;
  std::vector<ContactModel> models;
  std::vector<double> onsets_s;  // times the simulated tool entered contact
};

// Runs the simulation; `change` may alter each sample's force before anyone sees it.
RunResult run(const std::vector<EstimatorSpec>& specs, AdvisorRules rules = {},
              const std::function<double(const sim::SimSample&)>& change = {},
              const sim::SimulationConfig& config = {}) {
  sim::GrindingSimulator simulator(config);
  std::vector<std::unique_ptr<estimation::Estimator>> estimators;
  for (const auto& spec : specs) {
    estimation::EstimatorConfig c;
    c.id = spec.id;
    c.algorithm = spec.algorithm;
    c.exponent = spec.exponent;
    estimators.push_back(estimation::make_estimator(c));
  }
  Advisor advisor(rules);
  ContactModelFeed feed(rules.feed, rules.validity);
  RunResult result;
  bool was_in_contact = false;
  while (auto s = simulator.next()) {
    if (change) s->force_n = change(*s);
    if (s->in_contact && !was_in_contact) result.onsets_s.push_back(s->time_s);
    was_in_contact = s->in_contact;
    advisor.on_sample(
        SampleInput{kStream, s->seq, s->time_s, s->force_n, s->power_w, s->in_contact});
    for (std::size_t i = 0; i < specs.size(); ++i) {
      estimation::ContactMeasurement m{s->time_s, s->penetration_m, s->velocity_mps,
                                       specs[i].force ? specs[i].force(*s) : s->force_n};
      EstimateInput input{specs[i].id, kStream, s->seq, s->time_s, estimators[i]->update(m)};
      advisor.on_estimate(input);
      if (auto model = feed.on_estimate(input)) result.models.push_back(*model);
    }
  }
  result.advisories = advisor.take();
  return result;
}

const std::vector<EstimatorSpec> kDemo{{"ukf", "ukf", 1.0, {}}, {"rls", "rls", 1.0, {}}};

std::string describe(const std::vector<Advisory>& advisories) {
  std::string out;
  for (const auto& a : advisories) {
    out += a.code + " " + a.estimator_id + " at " + std::to_string(a.stamp_s) + " s: " + a.message +
           "\n";
  }
  return out;
}

TEST(AdvisorSim, AtItsDefaultsTheFiveLevelRunIsAdvisedOnlyAboutThePowersAbove2000W) {
  const auto result = run(kDemo);
  std::vector<double> powers;
  for (const auto& a : result.advisories) {
    ASSERT_EQ(a.code, "power_above_limit") << describe(result.advisories);
    powers.push_back(a.value);
  }
  EXPECT_EQ(powers, (std::vector<double>{2500.0, 3000.0})) << describe(result.advisories);
}

TEST(AdvisorSim, EveryEstimatorAtBothExponentsLeavesOnlyThePowerAdvisories) {
  for (const double n : {1.0, 1.5}) {
    SCOPED_TRACE(n);
    sim::SimulationConfig config;
    config.exponent = n;
    if (n != 1.0) config.levels = sim::exponent_1_5_levels();
    const std::vector<EstimatorSpec> all{{"ukf", "ukf", n, {}},
                                         {"ukf-n", "ukf-n", n, {}},
                                         {"rls", "rls", n, {}},
                                         {"rls-log", "rls-log", n, {}}};
    const auto result = run(all, {}, {}, config);
    std::size_t power = 0;
    for (const auto& a : result.advisories) power += a.code == "power_above_limit";
    EXPECT_EQ(power, 2u);
    EXPECT_EQ(result.advisories.size(), power) << describe(result.advisories);
  }
}

TEST(AdvisorSim, AStiffnessStepOfFifteenPercentMidContactIsAdvisedWithinOneSecond) {
  // The third contact (2000 W, below the power limit) from 10 s of it on... its middle: h
  // becomes 1.15 h, i.e. the force gains 0.15 h x^n.
  double step_s = -1.0;
  const auto stepped = [&step_s](const sim::SimSample& s) {
    if (s.segment != 2) return s.force_n;
    if (step_s < 0.0) step_s = s.time_s + 5.0;
    if (s.time_s < step_s) return s.force_n;
    return s.force_n + 0.15 * s.true_stiffness * std::pow(s.true_penetration_m, s.true_exponent);
  };
  const auto result = run(kDemo, {}, stepped);
  ASSERT_GT(step_s, 0.0);
  std::map<std::string, double> drift_at;
  for (const auto& a : result.advisories) {
    if (a.code == "power_above_limit") continue;
    if (a.code == "stiffness_drift" && !drift_at.count(a.estimator_id)) {
      drift_at[a.estimator_id] = a.stamp_s;
      EXPECT_NEAR(a.value / a.reference, 1.15, 0.03) << a.message;
    }
  }
  for (const auto& spec : kDemo) {
    ASSERT_TRUE(drift_at.count(spec.id)) << spec.id << "\n" << describe(result.advisories);
    const double delay = drift_at[spec.id] - step_s;
    std::cout << spec.id << ": stiffness drift advised " << delay << " s after the step\n";
    EXPECT_GE(delay, 0.0);
    EXPECT_LE(delay, 1.0);
  }
}

TEST(AdvisorSim, TheFeedCarriesAValidModelWithinOneSecondOfEveryContactOnset) {
  for (const std::string chosen : {"", "rls"}) {
    SCOPED_TRACE("feed estimator '" + chosen + "'");
    AdvisorRules rules;
    rules.feed.estimator_id = chosen;
    const auto result = run(kDemo, rules);
    ASSERT_EQ(result.onsets_s.size(), 5u);
    for (const double onset : result.onsets_s) {
      double first_valid = -1.0;
      for (const auto& m : result.models) {
        if (m.stamp_s >= onset && m.valid) {
          first_valid = m.stamp_s;
          break;
        }
      }
      ASSERT_GE(first_valid, onset) << "never valid after the onset at " << onset << " s";
      std::cout << "valid " << first_valid - onset << " s after the onset at " << onset << " s\n";
      EXPECT_LE(first_valid - onset, 1.0);
    }
    // Out of contact the model is never valid, and it always names its estimator.
    for (const auto& m : result.models) {
      if (m.reason == "out_of_contact") {
        EXPECT_FALSE(m.valid);
      }
      if (!chosen.empty()) {
        EXPECT_EQ(m.estimator_id, chosen);
      }
    }
  }
}

TEST(AdvisorSim, AnEstimatorFedACorruptedForceIsAdvisedAsNoLongerFitting) {
  // From the middle of the second contact on, rls's force channel picks up 0.5 N of noise.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  double corrupt_from_s = -1.0;
  auto specs = kDemo;
  specs[1].force = [&](const sim::SimSample& s) {
    if (s.segment == 1 && corrupt_from_s < 0.0) corrupt_from_s = s.time_s + 5.0;
    if (corrupt_from_s < 0.0 || s.time_s < corrupt_from_s) return s.force_n;
    return s.force_n + noise(rng);
  };
  const auto result = run(specs);
  bool rls_advised = false;
  for (const auto& a : result.advisories) {
    if (a.code != "fit_degraded") continue;
    EXPECT_EQ(a.estimator_id, "rls") << a.message;
    if (a.estimator_id == "rls" && !rls_advised) {
      rls_advised = true;
      EXPECT_GE(a.stamp_s, corrupt_from_s);
      EXPECT_LE(a.stamp_s, corrupt_from_s + 2.0) << "one window after the corruption";
    }
  }
  EXPECT_TRUE(rls_advised) << describe(result.advisories);
}

TEST(AdvisorSim, EstimatorsThatDisagreeBeyondTheirUncertaintyAreAdvised) {
  // rls with a wrong exponent (1.2 on n = 1 data) fits another h.
  auto specs = kDemo;
  specs[1].exponent = 1.2;
  const auto result = run(specs);
  bool advised = false;
  for (const auto& a : result.advisories) advised |= a.code == "estimators_disagree";
  EXPECT_TRUE(advised) << describe(result.advisories);
}

}  // namespace
}  // namespace grindid::advisor
