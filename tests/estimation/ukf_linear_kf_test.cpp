// With n fixed the measurement is linear in [h b], so the unscented transform is exact and the
// paper's UKF must reproduce the linear Kalman filter for a random walk. The reference below is
// an independent textbook KF in physical units (no scaling, no sigma points).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "contact_signal.hpp"
#include "grindid/estimation/estimator_base.hpp"

namespace grindid::estimation::testing {
namespace {

struct LinearKalmanFilter {
  Eigen::Vector2d x;
  Eigen::Matrix2d P;
  Eigen::Vector2d scale;  // h0, b0
  Eigen::Vector2d q;      // relative walk per sample
  double R;

  void update(double xn, double velocity, double force) {
    // The relative random walk of estimator.hpp, floored at 1 % of the initial scale.
    for (int i = 0; i < 2; ++i) {
      const double walk = q(i) * std::max(std::abs(x(i)), 0.01 * scale(i));
      P(i, i) += walk * walk;
    }
    const Eigen::Vector2d H(xn, xn * velocity);
    const double S = H.dot(P * H) + R;
    const Eigen::Vector2d K = P * H / S;
    x += K * (force - H.dot(x));
    P -= K * S * K.transpose();
    P = (0.5 * (P + P.transpose())).eval();
  }
};

double relative(double a, double b, double scale) {
  return std::abs(a - b) / scale;
}

void expect_matches_kf(double n, double alpha) {
  EstimatorConfig config = config_for("ukf", n);
  config.alpha = alpha;
  config.nis_gate = 0.0;  // the reference has no gate, no robust weights, no change detector
  config.huber_threshold = 0.0;
  config.change_detection_samples = 0;
  config.contact_reopen_rel = 0.0;
  // A faster walk than the default, so that the state-dependent process noise matters.
  config.stiffness_process_rel = 1.0e-3;
  config.damping_process_rel = 1.0e-3;
  auto estimator = make_estimator(config);
  auto& base = dynamic_cast<EstimatorBase&>(*estimator);

  LinearKalmanFilter kf;
  kf.x << config.initial_stiffness, config.initial_damping;
  kf.P = Eigen::Vector2d(config.initial_stiffness_sd * config.initial_stiffness_sd,
                         config.initial_damping_sd * config.initial_damping_sd)
             .asDiagonal();
  kf.scale << config.initial_stiffness, config.initial_damping;
  kf.q << config.stiffness_process_rel, config.damping_process_rel;
  kf.R = config.force_noise_sd * config.force_noise_sd;

  std::vector<ContactMeasurement> data;
  ContactSignal signal(5);
  signal.contact(data, {1.64e4, 222.2, n}, 20.0);  // 10240 samples
  double worst_state = 0.0;
  double worst_covariance = 0.0;
  for (const auto& m : data) {
    const Estimate e = estimator->update(m);
    ASSERT_TRUE(e.flags & kUpdated);
    kf.update(std::pow(m.penetration_m, n), m.velocity_mps, m.force_n);
    worst_state = std::max(worst_state, relative(e.stiffness, kf.x(0), std::abs(kf.x(0))));
    worst_state = std::max(worst_state, relative(e.damping, kf.x(1), std::abs(kf.x(1))));
    const Eigen::MatrixXd P = base.parameter_covariance();
    const double cross_scale = std::sqrt(kf.P(0, 0) * kf.P(1, 1));
    worst_covariance = std::max(worst_covariance, relative(P(0, 0), kf.P(0, 0), kf.P(0, 0)));
    worst_covariance = std::max(worst_covariance, relative(P(1, 1), kf.P(1, 1), kf.P(1, 1)));
    worst_covariance = std::max(worst_covariance, relative(P(0, 1), kf.P(0, 1), cross_scale));
  }
  EXPECT_LT(worst_state, 1e-9);
  EXPECT_LT(worst_covariance, 1e-9);
  // The comparison is not vacuous: the filter moved far from its initial state.
  EXPECT_GT(relative(kf.x(0), config.initial_stiffness, config.initial_stiffness), 0.5);
}

TEST(UkfLinearKalmanFilter, EqualsTheLinearKalmanFilterForFixedExponentOne) {
  expect_matches_kf(1.0, 1.0e-3);
}

TEST(UkfLinearKalmanFilter, EqualsTheLinearKalmanFilterForFixedExponentOneAndAHalf) {
  expect_matches_kf(1.5, 1.0e-3);
}

TEST(UkfLinearKalmanFilter, EqualsTheLinearKalmanFilterForWideSigmaPoints) {
  expect_matches_kf(1.0, 1.0);
}

}  // namespace
}  // namespace grindid::estimation::testing
