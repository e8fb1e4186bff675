// "ukf": the paper's filter. State [h b] with fixed n, random walk, augmented with process and
// measurement noise (L = 5, 11 sigma points). Internally the state is [h/h0, b/b0] (h0, b0 the
// initial values) so both components are O(1); this changes no result, only conditioning.
// h and b are not constrained here (the paper's form); for a linear measurement the filter is
// the linear Kalman filter.
#include <Eigen/Core>

#include "estimate_format.hpp"
#include "estimators.hpp"
#include "grindid/estimation/hunt_crossley.hpp"
#include "grindid/estimation/unscented_filter.hpp"

namespace grindid::estimation::detail {
namespace {

using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

// g(s) = x^n h0 s_h + x^n x-dot b0 s_b: linear in the scaled state.
class FixedExponentModel {
 public:
  void prepare(double xn, double velocity, double h0, double b0) {
    phi_ << xn * h0, xn * velocity * b0;
  }
  double at(const Vector2& s) const { return phi_.dot(s); }
  void deviations(const Vector2& d, double& plus, double& minus) const {
    plus = phi_.dot(d);
    minus = -plus;
  }
  bool constrain(Vector2&, const Matrix2&) const { return false; }

 private:
  Vector2 phi_ = Vector2::Zero();
};

class UkfEstimator final : public EstimatorBase {
 public:
  UkfEstimator(const EstimatorConfig& c, const WarningSink& warn)
      : EstimatorBase(c, warn),
        h0_(c.initial_stiffness),
        b0_(damping_scale(c)),
        filter_(
            Vector2(c.initial_stiffness / h0_, c.initial_damping / b0_),
            Vector2(square(c.initial_stiffness_sd / h0_), square(c.initial_damping_sd / b0_))
                .asDiagonal(),
            process_sd(c, Vector2(c.initial_stiffness / h0_, c.initial_damping / b0_)).cwiseAbs2(),
            square(c.force_noise_sd), make_sigma_weights(5, c.alpha, c.beta, c.kappa, warn)) {}

  Estimate current() const override {
    const auto& s = filter_.state();
    const auto& P = filter_.covariance();
    Estimate e;
    e.stiffness = s(0) * h0_;
    e.damping = s(1) * b0_;
    e.exponent = config().exponent;
    e.stiffness_sd = h0_ * sd_from_variance(P(0, 0));
    e.damping_sd = b0_ * sd_from_variance(P(1, 1));
    return e;
  }

  std::string summary() const override {
    const auto& c = config();
    return "ukf (paper form, n fixed = " + number(c.exponent) + "): alpha " + number(c.alpha) +
           ", beta " + number(c.beta) + ", kappa " + number(c.kappa) + ", q_h " +
           number(c.stiffness_process_rel) + ", q_b " + number(c.damping_process_rel) +
           " (relative), sigma_F " + number(c.force_noise_sd) + " N, gate " + number(c.nis_gate);
  }

  Eigen::MatrixXd parameter_covariance() const override {
    const Vector2 scale(h0_, b0_);
    return scale.asDiagonal() * filter_.covariance() * scale.asDiagonal();
  }

  void inject_internal_covariance(const Eigen::MatrixXd& P) override {
    filter_.set_covariance(checked_square<2>(P));
  }

 protected:
  void open_for_new_contact(double rel) override {
    const Vector2& s = filter_.state();
    filter_.add_variance(
        Vector2(square(rel * relative_scale(s(0))), square(rel * relative_scale(s(1)))));
  }

  Fused fuse(const ContactMeasurement& m, Estimate& e) override {
    filter_.set_process_sd(process_sd(config(), filter_.state()));
    model_.prepare(penetration_power(m.penetration_m, config().exponent), m.velocity_mps, h0_, b0_);
    const UnscentedStep step = filter_.update(model_, m.force_n, robust(), detector());
    return report(step, step.predicted, step.innovation, e);
  }

 private:
  // The relative random walk (estimator.hpp) in the scaled state.
  static Vector2 process_sd(const EstimatorConfig& c, const Vector2& s) {
    return Vector2(c.stiffness_process_rel * relative_scale(s(0)),
                   c.damping_process_rel * relative_scale(s(1)));
  }

  double h0_;
  double b0_;
  FixedExponentModel model_;
  UnscentedFilter<2> filter_;
};

}  // namespace

std::unique_ptr<EstimatorBase> make_ukf(const EstimatorConfig& config, const WarningSink& warn) {
  validate_config(config);
  return std::make_unique<UkfEstimator>(config, warn);
}

}  // namespace grindid::estimation::detail
