// The factory and its validation: every invalid tuning value is rejected with a message that
// starts with the field's name (the YAML layer turns it into file:line:key).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "grindid/estimation/estimator.hpp"
#include "grindid/estimation/sigma_points.hpp"

namespace grindid::estimation {
namespace {

EstimatorConfig config_for(const std::string& algorithm) {
  EstimatorConfig c;
  c.id = "x";
  c.algorithm = algorithm;
  return c;
}

std::string rejection(const EstimatorConfig& c) {
  try {
    make_estimator(c);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

struct Case {
  const char* field;
  std::function<void(EstimatorConfig&)> spoil;
  bool sigma_points_only = false;  // only the UKFs use it
};

const std::vector<Case>& invalid_cases() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  static const std::vector<Case> cases = {
      {"exponent", [](EstimatorConfig& c) { c.exponent = 0.0; }},
      {"exponent", [=](EstimatorConfig& c) { c.exponent = nan; }},
      {"exponent_min", [](EstimatorConfig& c) { c.exponent_min = 2.5; }},  // above max
      {"exponent_min", [](EstimatorConfig& c) { c.exponent_min = -1.0; }},
      {"exponent_max", [](EstimatorConfig& c) { c.exponent_max = 0.0; }},
      {"initial_stiffness", [](EstimatorConfig& c) { c.initial_stiffness = 0.0; }},
      {"initial_damping", [](EstimatorConfig& c) { c.initial_damping = -1.0; }},
      {"initial_stiffness_sd", [](EstimatorConfig& c) { c.initial_stiffness_sd = -1.0; }},
      {"initial_damping_sd", [](EstimatorConfig& c) { c.initial_damping_sd = 0.0; }},
      {"initial_exponent_sd", [](EstimatorConfig& c) { c.initial_exponent_sd = -0.1; }},
      {"stiffness_process_rel", [](EstimatorConfig& c) { c.stiffness_process_rel = -1e-3; }},
      {"damping_process_rel", [=](EstimatorConfig& c) { c.damping_process_rel = nan; }},
      {"exponent_process_sd", [](EstimatorConfig& c) { c.exponent_process_sd = -1e-6; }},
      {"force_noise_sd", [](EstimatorConfig& c) { c.force_noise_sd = 0.0; }},
      {"alpha", [](EstimatorConfig& c) { c.alpha = 0.0; }},
      {"alpha", [](EstimatorConfig& c) { c.alpha = -1e-3; }},
      {"beta", [=](EstimatorConfig& c) { c.beta = nan; }},
      {"kappa", [](EstimatorConfig& c) { c.kappa = -20.0; }, true},  // L + kappa < 0
      {"forgetting_factor", [](EstimatorConfig& c) { c.forgetting_factor = 0.0; }},
      {"forgetting_factor", [](EstimatorConfig& c) { c.forgetting_factor = 1.0001; }},
      {"stiffness_forgetting_factor",
       [](EstimatorConfig& c) { c.stiffness_forgetting_factor = -0.5; }},
      {"exponent_forgetting_factor",
       [](EstimatorConfig& c) { c.exponent_forgetting_factor = 2.0; }},
      {"max_covariance_trace", [](EstimatorConfig& c) { c.max_covariance_trace = 0.0; }},
      {"min_penetration_m", [](EstimatorConfig& c) { c.min_penetration_m = -1e-6; }},
      {"min_force_n", [=](EstimatorConfig& c) { c.min_force_n = nan; }},
      {"nis_gate", [=](EstimatorConfig& c) { c.nis_gate = nan; }},
      {"force_saturation_n", [](EstimatorConfig& c) { c.force_saturation_n = -500.0; }},
      {"force_saturation_n", [=](EstimatorConfig& c) { c.force_saturation_n = nan; }},
      {"nis_alarm_mean", [=](EstimatorConfig& c) { c.nis_alarm_mean = nan; }},
      {"correlation_alarm", [=](EstimatorConfig& c) { c.correlation_alarm = nan; }},
      {"innovation_monitor_samples", [](EstimatorConfig& c) { c.innovation_monitor_samples = -1; }},
      {"huber_threshold", [=](EstimatorConfig& c) { c.huber_threshold = nan; }},
      {"contact_reopen_rel", [](EstimatorConfig& c) { c.contact_reopen_rel = -0.1; }},
      {"change_detection_samples", [](EstimatorConfig& c) { c.change_detection_samples = -1; }},
      {"initial_force_offset_sd", [](EstimatorConfig& c) { c.initial_force_offset_sd = 0.0; }},
      {"force_offset_process_sd", [=](EstimatorConfig& c) { c.force_offset_process_sd = nan; }},
      {"force_offset_process_sd", [](EstimatorConfig& c) { c.force_offset_process_sd = -1e-4; }},
  };
  return cases;
}

TEST(EstimatorConfig, DefaultsAreValidForEveryAlgorithm) {
  for (const auto& algorithm : known_algorithms()) {
    EXPECT_EQ(rejection(config_for(algorithm)), "") << algorithm;
  }
}

TEST(EstimatorConfig, KnownAlgorithmsAreTheFourDocumentedOnes) {
  EXPECT_EQ(known_algorithms(), (std::vector<std::string>{"ukf", "ukf-n", "rls", "rls-log"}));
}

TEST(EstimatorConfig, TheRegistrySaysWhichAlgorithmsEstimateTheExponent) {
  std::vector<std::string> with_n;
  for (const auto& algorithm : known_algorithms()) {
    if (estimates_exponent(algorithm)) with_n.push_back(algorithm);
  }
  EXPECT_EQ(with_n, (std::vector<std::string>{"ukf-n", "rls-log"}));
  EXPECT_FALSE(estimates_exponent("no-such-algorithm"));
  // The estimators agree: a fixed-n algorithm reports its configured n and no sd for it.
  for (const auto& algorithm : known_algorithms()) {
    EstimatorConfig config;
    config.algorithm = algorithm;
    const Estimate e = make_estimator(config)->current();
    EXPECT_EQ(e.exponent_sd > 0.0, estimates_exponent(algorithm)) << algorithm;
  }
}

TEST(EstimatorConfig, EveryInvalidValueIsRejectedNamingItsField) {
  for (const auto& algorithm : known_algorithms()) {
    for (const auto& c : invalid_cases()) {
      if (c.sigma_points_only && algorithm.rfind("ukf", 0) != 0) continue;
      EstimatorConfig config = config_for(algorithm);
      c.spoil(config);
      const std::string message = rejection(config);
      EXPECT_EQ(message.rfind(std::string(c.field) + ":", 0), 0u)
          << algorithm << ", " << c.field << ": got '" << message << "'";
    }
  }
}

TEST(EstimatorConfig, ForceOffsetIsRejectedForRlsLogOnly) {
  for (const auto& algorithm : known_algorithms()) {
    EstimatorConfig c = config_for(algorithm);
    c.estimate_force_offset = true;
    const std::string message = rejection(c);
    if (algorithm == "rls-log") {
      EXPECT_EQ(message.rfind("estimate_force_offset:", 0), 0u) << message;
    } else {
      EXPECT_EQ(message, "") << algorithm;
    }
  }
}

TEST(EstimatorConfig, ForceOffsetStateIsReportedOnlyWhenEstimated) {
  for (const char* algorithm : {"ukf", "ukf-n", "rls"}) {
    EstimatorConfig c = config_for(algorithm);
    const Estimate off = make_estimator(c)->current();
    EXPECT_EQ(off.force_offset_n, 0.0) << algorithm;
    EXPECT_EQ(off.force_offset_sd, 0.0) << algorithm;
    c.estimate_force_offset = true;
    c.initial_force_offset_sd = 0.7;
    const Estimate on = make_estimator(c)->current();
    EXPECT_EQ(on.force_offset_n, 0.0) << algorithm;
    EXPECT_DOUBLE_EQ(on.force_offset_sd, 0.7) << algorithm;
  }
}

TEST(EstimatorConfig, UnknownAlgorithmIsRejectedListingTheKnownOnes) {
  const std::string message = rejection(config_for("ukff"));
  EXPECT_EQ(message.rfind("algorithm:", 0), 0u) << message;
  EXPECT_NE(message.find("'ukff'"), std::string::npos);
  EXPECT_NE(message.find("ukf, ukf-n, rls, rls-log"), std::string::npos) << message;
}

TEST(EstimatorConfig, InitialExponentOutsideItsBoundsIsRejectedWhereNIsEstimated) {
  for (const char* algorithm : {"ukf-n", "rls-log"}) {
    EstimatorConfig c = config_for(algorithm);
    c.exponent = 2.5;
    EXPECT_EQ(rejection(c).rfind("exponent:", 0), 0u) << algorithm;
  }
  for (const char* algorithm : {"ukf", "rls"}) {  // fixed n: the bounds do not apply
    EstimatorConfig c = config_for(algorithm);
    c.exponent = 2.5;
    EXPECT_EQ(rejection(c), "") << algorithm;
  }
}

TEST(EstimatorConfig, ZeroExponentSdIsFineWhereNIsFixed) {
  for (const char* algorithm : {"ukf", "rls"}) {
    EstimatorConfig c = config_for(algorithm);
    c.initial_exponent_sd = 0.0;
    EXPECT_EQ(rejection(c), "") << algorithm;
  }
  EstimatorConfig c = config_for("ukf-n");
  c.initial_exponent_sd = 0.0;
  EXPECT_EQ(rejection(c).rfind("initial_exponent_sd:", 0), 0u);
}

TEST(EstimatorConfig, KappaMakingLPlusLambdaZeroIsRejectedForTheUkfOnly) {
  // ukf: L = 5, ukf-n: L = 7. kappa = -5 gives L + lambda = 0 for the ukf.
  EstimatorConfig c = config_for("ukf");
  c.kappa = -5.0;
  EXPECT_EQ(rejection(c).rfind("kappa:", 0), 0u) << rejection(c);
  c.algorithm = "ukf-n";
  EXPECT_EQ(rejection(c), "");
  c.algorithm = "rls";  // no sigma points
  EXPECT_EQ(rejection(c), "");
}

TEST(EstimatorConfig, TinyLPlusLambdaIsWarnedAbout) {
  for (const char* algorithm : {"ukf", "ukf-n"}) {
    std::vector<std::string> warnings;
    const WarningSink sink = [&](std::string_view m) { warnings.emplace_back(m); };
    EstimatorConfig c = config_for(algorithm);
    make_estimator(c, sink);
    EXPECT_TRUE(warnings.empty()) << algorithm << ": defaults must not warn";
    c.alpha = 1.0e-5;  // L + lambda = 5e-10
    make_estimator(c, sink);
    ASSERT_EQ(warnings.size(), 1u) << algorithm;
    EXPECT_NE(warnings[0].find("L + lambda"), std::string::npos) << warnings[0];
    warnings.clear();
    c.alpha = 1.0e-3;
    c.kappa = -4.99;  // alpha^2 (L + kappa) nearly zero for L = 5
    make_estimator(c, sink);
    EXPECT_EQ(warnings.size(), std::string(algorithm) == "ukf" ? 1u : 0u) << algorithm;
  }
}

TEST(EstimatorConfig, SummaryNamesTheAlgorithm) {
  for (const auto& algorithm : known_algorithms()) {
    const auto estimator = make_estimator(config_for(algorithm));
    EXPECT_EQ(estimator->summary().rfind(algorithm + " ", 0), 0u) << estimator->summary();
    EXPECT_EQ(estimator->config().algorithm, algorithm);
  }
}

TEST(DescribeFlags, NamesEverySetFlag) {
  EXPECT_EQ(describe_flags(0), "none");
  EXPECT_EQ(describe_flags(kUpdated), "updated");
  EXPECT_EQ(describe_flags(kUpdated | kCovarianceRepaired), "updated|covariance_repaired");
  EXPECT_EQ(describe_flags(kSkippedNoContact), "skipped_no_contact");
  EXPECT_EQ(describe_flags(kSaturated), "saturated");
  EXPECT_EQ(describe_flags(kUpdated | kNisHigh), "updated|nis_high");
  EXPECT_EQ(describe_flags(kCorrelated), "correlated");
  EXPECT_EQ(describe_flags(kUpdated | kResumed), "updated|resumed");
  EXPECT_EQ(describe_flags(kRejectedGate | kRejectedNonFinite),
            "rejected_gate|rejected_non_finite");
  EXPECT_EQ(describe_flags(1u << 12), "unknown_0x1000");
}

TEST(SigmaWeights, MeanWeightsSumToOneAndTheSpreadIsAlphaSquaredTimesLPlusKappa) {
  const SigmaWeights w = make_sigma_weights(5, 1.0e-3, 2.0, 0.0, {});
  EXPECT_DOUBLE_EQ(w.spread, 5.0e-6);
  EXPECT_NEAR(w.mean_weight0 + 10.0 * w.weight, 1.0, 1e-9);
  EXPECT_NEAR(w.covariance_weight0 - w.mean_weight0, 1.0 - 1e-6 + 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.second_order_gain, 2.0 - 1e-6);
  const SigmaWeights wide = make_sigma_weights(7, 1.0, 2.0, 3.0, {});
  EXPECT_DOUBLE_EQ(wide.spread, 10.0);
  EXPECT_DOUBLE_EQ(wide.mean_weight0, 3.0 / 10.0);
}

}  // namespace
}  // namespace grindid::estimation
