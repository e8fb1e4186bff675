// "rls": recursive least squares on F = [x^n, x^n x-dot] . [h, b] with n fixed and textbook
// exponential forgetting (forgetting_factor). Regressors are scaled by the initial h0, b0, so
// the parameters are h/h0 and b/b0 (both O(1)) and max_covariance_trace is in relative
// variances. P is kept in covariance form for the configured noise variance sigma_F^2; the
// reported sds use P scaled by the noise variance the residuals show (an exponentially
// weighted mean of the NIS, same memory as the forgetting), so they stay honest when
// force_noise_sd is off. NIS = e^2 / (sigma_F^2 + phi^T P- phi) with the a-priori residual e.
#include <Eigen/Core>

#include "estimate_format.hpp"
#include "estimators.hpp"
#include "grindid/estimation/hunt_crossley.hpp"
#include "grindid/estimation/rls_filter.hpp"

namespace grindid::estimation::detail {
namespace {

using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

class RlsEstimator final : public EstimatorBase {
 public:
  RlsEstimator(const EstimatorConfig& c, const WarningSink& warn)
      : EstimatorBase(c, warn),
        h0_(c.initial_stiffness),
        b0_(damping_scale(c)),
        noise_variance_(c.force_noise_sd * c.force_noise_sd),
        rls_(Vector2(c.initial_stiffness / h0_, c.initial_damping / b0_),
             Vector2(square(c.initial_stiffness_sd / h0_), square(c.initial_damping_sd / b0_))
                 .asDiagonal(),
             Vector2::Constant(c.forgetting_factor), ForgettingMode::kUniform,
             c.max_covariance_trace) {}

  Estimate current() const override {
    const auto& theta = rls_.parameters();
    const auto& P = rls_.covariance();
    Estimate e;
    e.stiffness = theta(0) * h0_;
    e.damping = theta(1) * b0_;
    e.exponent = config().exponent;
    e.stiffness_sd = h0_ * sd_from_variance(P(0, 0) * variance_scale_);
    e.damping_sd = b0_ * sd_from_variance(P(1, 1) * variance_scale_);
    return e;
  }

  std::string summary() const override {
    const auto& c = config();
    return "rls (n fixed = " + number(c.exponent) + "): forgetting " + number(c.forgetting_factor) +
           ", max trace " + number(c.max_covariance_trace) + ", sigma_F " +
           number(c.force_noise_sd) + " N, gate " + number(c.nis_gate);
  }

  Eigen::MatrixXd parameter_covariance() const override {
    const Vector2 scale(h0_, b0_);
    return variance_scale_ * (scale.asDiagonal() * rls_.covariance() * scale.asDiagonal());
  }

  void inject_internal_covariance(const Eigen::MatrixXd& P) override {
    rls_.set_covariance(checked_square<2>(P));
  }

 protected:
  void open_for_new_contact(double rel) override {
    const Vector2& theta = rls_.parameters();
    rls_.add_variance(
        Vector2(square(rel * relative_scale(theta(0))), square(rel * relative_scale(theta(1)))));
  }

  Fused fuse(const ContactMeasurement& m, Estimate& e) override {
    const double xn = penetration_power(m.penetration_m, config().exponent);
    const Vector2 phi(xn * h0_, xn * m.velocity_mps * b0_);
    const RlsStep step = rls_.update(phi, m.force_n, noise_variance_, robust(), detector());
    if (step.fused) {
      const double lambda = config().forgetting_factor;
      variance_scale_ = lambda * variance_scale_ + (1.0 - lambda) * step.nis;
    }
    return report(step, step.predicted, step.innovation, e);
  }

 private:
  double h0_;
  double b0_;
  double noise_variance_;
  double variance_scale_ = 1.0;  // estimated / configured noise variance
  ForgettingRls<2> rls_;
};

}  // namespace

std::unique_ptr<EstimatorBase> make_rls(const EstimatorConfig& config, const WarningSink& warn) {
  validate_config(config);
  return std::make_unique<RlsEstimator>(config, warn);
}

}  // namespace grindid::estimation::detail
