// Input screening, gating, covariance repair: every path must leave the filter usable and report
// what happened through flags, counters and the warning sink.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "algorithm_params.hpp"
#include "contact_signal.hpp"
#include "grindid/estimation/estimator_base.hpp"

namespace grindid::estimation::testing {
namespace {

class Robustness : public ::testing::TestWithParam<std::string> {
 protected:
  // An estimator that has converged on 3 s of contact, plus the next clean samples.
  void SetUp() override {
    config_ = config_for(GetParam(), 1.0);
    estimator_ = make_estimator(config_, [this](std::string_view m) { warnings_.emplace_back(m); });
    ContactSignal signal(3);
    signal.contact(data_, truth_, 4.0);
    for (std::size_t i = 0; i < warmup_; ++i) estimator_->update(data_[i]);
  }

  EstimatorBase& base() { return dynamic_cast<EstimatorBase&>(*estimator_); }

  static void expect_same_state(const Estimate& a, const Estimate& b) {
    EXPECT_EQ(a.stiffness, b.stiffness);
    EXPECT_EQ(a.damping, b.damping);
    EXPECT_EQ(a.exponent, b.exponent);
    EXPECT_EQ(a.stiffness_sd, b.stiffness_sd);
    EXPECT_EQ(a.damping_sd, b.damping_sd);
    EXPECT_EQ(a.exponent_sd, b.exponent_sd);
  }

  Truth truth_{1.64e4, 222.2, 1.0};
  EstimatorConfig config_;
  std::unique_ptr<Estimator> estimator_;
  std::vector<std::string> warnings_;
  std::vector<ContactMeasurement> data_;
  std::size_t warmup_ = 3 * 512;
};

TEST_P(Robustness, NonFiniteInputLeavesTheStateUntouched) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ContactMeasurement bad[] = {data_[warmup_], data_[warmup_], data_[warmup_], data_[warmup_],
                              data_[warmup_]};
  bad[0].force_n = nan;
  bad[1].penetration_m = nan;
  bad[2].velocity_mps = inf;
  bad[3].time_s = nan;
  bad[4].force_n = -inf;
  const Estimate before = estimator_->current();
  const Eigen::MatrixXd covariance_before = base().parameter_covariance();
  const auto counters_before = estimator_->counters();
  for (const auto& m : bad) {
    const Estimate e = estimator_->update(m);
    EXPECT_EQ(e.flags, static_cast<std::uint32_t>(kRejectedNonFinite));
    expect_same_state(e, before);
  }
  expect_same_state(estimator_->current(), before);
  EXPECT_EQ(base().parameter_covariance(), covariance_before);
  EXPECT_EQ(estimator_->counters().rejected, counters_before.rejected + 5);
  EXPECT_EQ(estimator_->counters().updates, counters_before.updates);
  // And the filter carries on.
  EXPECT_TRUE(estimator_->update(data_[warmup_ + 1]).flags & kUpdated);
}

TEST_P(Robustness, NoContactSamplesAreSkippedWithoutTouchingTheState) {
  ContactMeasurement air = data_[warmup_];
  air.penetration_m = config_.min_penetration_m;  // not above x_min
  ContactMeasurement light = data_[warmup_];
  light.force_n = 0.5 * config_.min_force_n;
  ContactMeasurement negative = data_[warmup_];
  negative.penetration_m = -1e-3;
  const Estimate before = estimator_->current();
  const auto skipped = estimator_->counters().skipped;
  for (const auto& m : {air, light, negative}) {
    const Estimate e = estimator_->update(m);
    EXPECT_EQ(e.flags, static_cast<std::uint32_t>(kSkippedNoContact));
    EXPECT_EQ(e.innovation_n, 0.0);
    EXPECT_EQ(e.nis, 0.0);
    expect_same_state(e, before);
  }
  EXPECT_EQ(estimator_->counters().skipped, skipped + 3);
}

TEST_P(Robustness, NisGateRejectsAnInjectedOutlier) {
  ContactMeasurement outlier = data_[warmup_];
  outlier.force_n += 2.0;  // 100 sigma
  const Estimate before = estimator_->current();
  const auto rejected = estimator_->counters().rejected;
  const Estimate e = estimator_->update(outlier);
  EXPECT_EQ(e.flags, static_cast<std::uint32_t>(kRejectedGate));
  EXPECT_GT(e.nis, config_.nis_gate);
  EXPECT_NEAR(e.innovation_n, 2.0, 0.2);
  EXPECT_EQ(e.stiffness, before.stiffness);
  EXPECT_EQ(e.damping, before.damping);
  EXPECT_EQ(e.exponent, before.exponent);
  EXPECT_EQ(estimator_->counters().rejected, rejected + 1);
  // The clean sample after it is fused, with an ordinary NIS.
  const Estimate next = estimator_->update(data_[warmup_ + 1]);
  EXPECT_TRUE(next.flags & kUpdated);
  EXPECT_LT(next.nis, config_.nis_gate);
}

TEST_P(Robustness, TheSameOutlierIsFusedWhenTheGateIsDisabled) {
  config_.nis_gate = 0.0;
  config_.huber_threshold = 0.0;  // fused with its full weight
  auto ungated = make_estimator(config_);
  for (std::size_t i = 0; i < warmup_; ++i) ungated->update(data_[i]);
  ContactMeasurement outlier = data_[warmup_];
  outlier.force_n += 2.0;
  const Estimate before = ungated->current();
  const Estimate e = ungated->update(outlier);
  EXPECT_EQ(e.flags, static_cast<std::uint32_t>(kUpdated));
  EXPECT_NE(e.stiffness, before.stiffness);
}

TEST_P(Robustness, AnOutlierBurstNeitherMovesNorReopensTheFilter) {
  // 50 samples (0.1 s) of +5 N: a loose connector, an impact. Then clean data again.
  const Estimate before = estimator_->current();
  const auto reopened = estimator_->counters().reopened;
  std::size_t i = warmup_;
  for (int k = 0; k < 50; ++k) {
    ContactMeasurement m = data_[i++];
    m.force_n += 5.0;
    const Estimate e = estimator_->update(m);
    EXPECT_FALSE(e.flags & kReopened) << k;
  }
  Estimate after;
  while (i < data_.size()) {
    after = estimator_->update(data_[i++]);
    EXPECT_FALSE(after.flags & kReopened);
  }
  EXPECT_EQ(estimator_->counters().reopened, reopened);
  EXPECT_NEAR(after.stiffness / before.stiffness, 1.0, 1.0e-3);
  EXPECT_NEAR(after.damping, before.damping, before.damping_sd);
}

TEST_P(Robustness, AGenuineStepOfStiffnessIsTrackedWithinHalfASecond) {
  // The same contact, but h 10 % up from the end of the warm-up on (x unchanged).
  std::vector<ContactMeasurement> stepped;
  ContactSignal signal(3);
  const double x0 = std::pow(20.0 / truth_.stiffness, 1.0 / truth_.exponent);
  signal.contact_at(stepped, truth_, 3.0, x0);
  Truth stiffer = truth_;
  stiffer.stiffness *= 1.1;
  signal.contact_at(stepped, stiffer, 1.0, x0);
  ASSERT_EQ(stepped.size(), data_.size());
  const auto reopened = estimator_->counters().reopened;
  Estimate e;
  for (std::size_t i = warmup_; i < warmup_ + 256; ++i) e = estimator_->update(stepped[i]);
  EXPECT_GT(estimator_->counters().reopened, reopened);
  EXPECT_NEAR(e.stiffness / stiffer.stiffness, 1.0, 0.01);
  // And stays there.
  for (std::size_t i = warmup_ + 256; i < stepped.size(); ++i) e = estimator_->update(stepped[i]);
  EXPECT_NEAR(e.stiffness / stiffer.stiffness, 1.0, 0.005);
}

TEST_P(Robustness, ANonPositiveDefiniteCovarianceIsRepairedAndReported) {
  const int dim = static_cast<int>(base().parameter_covariance().rows());
  Eigen::MatrixXd broken = Eigen::MatrixXd::Identity(dim, dim);
  broken(0, 1) = broken(1, 0) = 2.0;  // eigenvalues -1 and 3
  base().inject_internal_covariance(broken);
  const Estimate e = estimator_->update(data_[warmup_]);
  EXPECT_TRUE(e.flags & kCovarianceRepaired) << describe_flags(e.flags);
  EXPECT_EQ(estimator_->counters().repaired, 1u);
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_NE(warnings_[0].find("repaired"), std::string::npos) << warnings_[0];
  // Repaired means usable: finite, PD, and the next samples are fused normally.
  for (std::size_t i = 1; i < 512; ++i) {
    const Estimate next = estimator_->update(data_[warmup_ + i]);
    ASSERT_TRUE(std::isfinite(next.stiffness) && std::isfinite(next.damping));
    EXPECT_FALSE(next.flags & kCovarianceRepaired);
  }
  const Eigen::MatrixXd P = base().parameter_covariance();
  EXPECT_TRUE(P.allFinite());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(P);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  EXPECT_EQ(estimator_->counters().repaired, 1u);
}

TEST_P(Robustness, ANonFiniteCovarianceIsRepairedNotPropagated) {
  const int dim = static_cast<int>(base().parameter_covariance().rows());
  Eigen::MatrixXd broken = Eigen::MatrixXd::Constant(dim, dim, std::nan(""));
  base().inject_internal_covariance(broken);
  const Estimate e = estimator_->update(data_[warmup_]);
  EXPECT_TRUE(e.flags & kCovarianceRepaired);
  EXPECT_TRUE(std::isfinite(e.stiffness) && std::isfinite(e.stiffness_sd));
  EXPECT_TRUE(std::isfinite(e.damping) && std::isfinite(e.damping_sd));
  EXPECT_TRUE(base().parameter_covariance().allFinite());
}

TEST_P(Robustness, InjectingAWronglySizedCovarianceIsRejected) {
  EXPECT_THROW(base().inject_internal_covariance(Eigen::MatrixXd::Identity(5, 5)),
               std::invalid_argument);
}

TEST_P(Robustness, MeanNisIsAboutOneWhenTheNoiseIsConfiguredRight) {
  // Consistency of the innovation variance: with the configured sigma_F equal to the true one
  // (and no penetration noise), the NIS averages 1 (chi-square, 1 dof).
  config_.force_noise_sd = 0.02;
  auto estimator = make_estimator(config_);
  SignalSpec spec;
  spec.penetration_noise_sd = 0.0;
  spec.velocity_noise_sd = 0.0;
  ContactSignal signal(8, spec);
  std::vector<ContactMeasurement> data;
  signal.contact(data, truth_, 12.0);
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Estimate e = estimator->update(data[i]);
    if (i > 2 * 512 && (e.flags & kUpdated)) {
      sum += e.nis;
      ++count;
    }
  }
  EXPECT_NEAR(sum / count, 1.0, 0.1);
}

TEST_P(Robustness, ReportedSdsMatchTheActualSpreadOfTheDampingEstimate) {
  // The damping sd claimed by the filter should be the right order of magnitude: compare it
  // with the spread of the settled estimate over independent runs.
  std::vector<double> finals;
  double claimed = 0.0;
  for (int seed = 0; seed < 12; ++seed) {
    auto estimator = make_estimator(config_);
    ContactSignal signal(1000 + seed);
    std::vector<ContactMeasurement> data;
    signal.contact(data, truth_, 8.0);
    Estimate e;
    for (const auto& m : data) e = estimator->update(m);
    finals.push_back(e.damping);
    claimed += e.damping_sd / 12.0;
  }
  double mean = 0.0;
  for (double v : finals) mean += v / finals.size();
  double var = 0.0;
  for (double v : finals) var += (v - mean) * (v - mean) / (finals.size() - 1);
  const double actual = std::sqrt(var);
  EXPECT_GT(claimed, 0.4 * actual);
  EXPECT_LT(claimed, 3.0 * actual);
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, Robustness,
                         ::testing::Values("ukf", "ukf-n", "rls", "rls-log"), algorithm_name);

}  // namespace
}  // namespace grindid::estimation::testing
