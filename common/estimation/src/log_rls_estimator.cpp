// "rls-log": the log-linear RLS of Haddadi & Hashtrudi-Zaad (2012), which identifies n too.
//   ln F = ln h + n ln x + ln(1 + (b/h) x-dot)  ~  ln h + n ln x + (b/h) x-dot
// The linearisation ln(1+z) ~ z is what makes the model linear in [ln h, n, b/h]; here
// z = (b/h) x-dot ~ 0.0135 s * 0.04 m/s ~ 5e-4, so the neglected z^2/2 is ~1e-7 of ln F, far
// below the 1e-3 relative force noise.
// Internals:
//  * Parameters theta = [a, n, c], a = ln h + n l0 (l0 = ln x of the first contact sample) and
//    c = (b/h) / c0 (c0 = b0/h0). Centring ln x removes the near-collinearity of ln h and n
//    (ln x ~ -4.5..-7 varies by only a few percent within a contact) and scaling c makes it O(1).
//  * The noise of ln F is sigma_F / F, so each sample is weighted with r = (sigma_F / F)^2.
//  * Per-parameter forgetting (rls_filter.hpp): ln h with stiffness_forgetting_factor, b/h with
//    forgetting_factor, n with exponent_forgetting_factor (much slower). n is a material
//    constant, and most of what the data say about it comes from the engagement /
//    disengagement ramps, where ln x sweeps a wide range; forgetting it with the ~3 s memory of
//    b/h left the settled n noticeably noisier (and h with it: at n = 1.5, ln x ~ -4.5 turns
//    0.1 % of n into ~0.7 % of h). Forgetting adds (1/lambda_i - 1) P_ii to each variance, so
//    the slow n keeps its information while ln h follows a new power level.
//  * n is clamped to [exponent_min, exponent_max]; a and c follow along their covariance.
//  * Guards: only x > max(min_penetration_m, 0) and F > max(min_force_n, 0) reach the logarithms.
//  * Reported h = exp(ln h), b = c c0 h; sds by the delta method from the covariance of
//    [ln h, n, c], scaled by the noise variance the residuals show (as in rls).
//  * innovation_n and predicted_force_n are in newtons (model force from the prior); the NIS
//    and the gate use the log-domain residual and its predicted variance.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "estimate_format.hpp"
#include "estimators.hpp"
#include "grindid/estimation/hunt_crossley.hpp"
#include "grindid/estimation/rls_filter.hpp"

namespace grindid::estimation::detail {
namespace {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

class LogRlsEstimator final : public StatefulEstimator<LogRlsEstimator> {
 public:
  LogRlsEstimator(const EstimatorConfig& c, const WarningSink& warn)
      : StatefulEstimator(c, warn),
        c0_(damping_scale(c) / c.initial_stiffness),
        rls_(Vector3(std::log(c.initial_stiffness), c.exponent,
                     c.initial_damping / c.initial_stiffness / c0_),
             initial_covariance(c, c0_),
             Vector3(c.stiffness_forgetting_factor, c.exponent_forgetting_factor,
                     c.forgetting_factor),
             ForgettingMode::kPerParameter, c.max_covariance_trace) {}

  // The centring, the noise scale the residuals show and the filter; c0 comes from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("log_x0", self.log_x0_);
    a("centred", self.centred_);
    a("variance_scale", self.variance_scale_);
    a.part("rls", self.rls_);
  }

  Estimate current() const override {
    const auto& theta = rls_.parameters();
    const auto& P = rls_.covariance();
    // Covariance of [ln h, n, c] from the centred one (ln h = a - n l0), only the entries used.
    const double l0 = log_x0_;
    const double var_log_h = P(0, 0) - 2.0 * l0 * P(0, 1) + l0 * l0 * P(1, 1);
    const double cov_log_h_c = P(0, 2) - l0 * P(1, 2);
    Estimate e;
    e.stiffness = std::exp(theta(0) - theta(1) * l0);
    e.exponent = theta(1);
    e.damping = theta(2) * c0_ * e.stiffness;
    // Delta method: h = e^lnh, b = c c0 e^lnh; scaled by the noise variance the residuals show.
    const double db_dc = c0_ * e.stiffness;
    e.stiffness_sd = e.stiffness * sd_from_variance(var_log_h * variance_scale_);
    e.damping_sd = sd_from_variance((e.damping * e.damping * var_log_h + db_dc * db_dc * P(2, 2) +
                                     2.0 * e.damping * db_dc * cov_log_h_c) *
                                    variance_scale_);
    e.exponent_sd = sd_from_variance(P(1, 1) * variance_scale_);
    return e;
  }

  std::string summary() const override {
    const auto& c = config();
    return "rls-log (log-linear, n estimated in [" + number(c.exponent_min) + ", " +
           number(c.exponent_max) + "]): forgetting ln h " + number(c.stiffness_forgetting_factor) +
           ", b/h " + number(c.forgetting_factor) + ", n " + number(c.exponent_forgetting_factor) +
           ", max trace " + number(c.max_covariance_trace) + ", sigma_F " +
           number(c.force_noise_sd) + " N, gate " + number(c.nis_gate);
  }

  Eigen::MatrixXd parameter_covariance() const override {
    const Estimate e = current();
    const Matrix3 P = uncentred_covariance() * variance_scale_;
    // Rows: h, b, n; columns: ln h, n, c.
    Matrix3 G;
    G << e.stiffness, 0.0, 0.0, e.damping, 0.0, c0_ * e.stiffness, 0.0, 1.0, 0.0;
    return G * P * G.transpose();
  }

  void inject_internal_covariance(const Eigen::MatrixXd& P) override {
    rls_.set_covariance(checked_square<3>(P));
  }

 protected:
  // a = ln h + n l0 carries ln h; c = (b/h)/c0.
  // b/h moves with b when h does not; with both, ln h by h's relative sd.
  void widen(double stiffness_rel, double damping_rel) override {
    rls_.add_variance(Vector3(square(stiffness_rel), 0.0,
                              square(damping_rel * relative_scale(rls_.parameters()(2)))));
  }

  Estimate fuse(const ContactMeasurement& m, Fused& outcome) override {
    const double log_x = std::log(m.penetration_m);
    if (!centred_) {
      recentre(log_x);
      centred_ = true;
    }
    const Vector3 phi(1.0, log_x - log_x0_, m.velocity_mps * c0_);
    const double relative_noise = config().force_noise_sd / m.force_n;
    // The full model force from the prior: h x^n (1 + (b/h) x-dot) = e^(a + n (ln x - l0)) (...).
    const Vector3& prior = rls_.parameters();
    const double predicted = std::exp(prior(0) + prior(1) * phi(1)) * (1.0 + prior(2) * phi(2));
    const RlsStep step = rls_.update(phi, std::log(m.force_n), relative_noise * relative_noise,
                                     robust(), detector());
    if (step.fused) {
      clamp_exponent();
      const double lambda = config().forgetting_factor;
      variance_scale_ = lambda * variance_scale_ + (1.0 - lambda) * step.nis;
    }
    // The damping regressor with the n of the update (the estimate after it): x^n = e^(n ln x).
    Estimate e = report(step, predicted, m.force_n - predicted, 0.0, outcome);
    outcome.damping_regressor = std::exp(e.exponent * log_x) * m.velocity_mps;
    return e;
  }

 private:
  static Matrix3 initial_covariance(const EstimatorConfig& c, double c0) {
    const double rel_h = c.initial_stiffness_sd / c.initial_stiffness;
    const double rel_b = c.initial_damping_sd / (c0 * c.initial_stiffness);
    const double c_init = c.initial_damping / c.initial_stiffness / c0;
    // var(ln h) ~ (sd_h/h)^2; var(c) from c = b/h to first order.
    return Vector3(rel_h * rel_h, c.initial_exponent_sd * c.initial_exponent_sd,
                   rel_b * rel_b + c_init * c_init * rel_h * rel_h)
        .asDiagonal();
  }

  // theta' = J theta with a' = a + n (l_new - l_old).
  void recentre(double log_x) {
    Matrix3 J = Matrix3::Identity();
    J(0, 1) = log_x - log_x0_;
    rls_.transform(J);
    log_x0_ = log_x;
  }

  // Covariance of [ln h, n, c] (undoing the centring).
  Matrix3 uncentred_covariance() const {
    Matrix3 J = Matrix3::Identity();
    J(0, 1) = -log_x0_;
    return J * rls_.covariance() * J.transpose();
  }

  void clamp_exponent() {
    Vector3 theta = rls_.parameters();
    const Matrix3& P = rls_.covariance();
    const double n = std::clamp(theta(1), config().exponent_min, config().exponent_max);
    if (n == theta(1)) return;
    const double shift = n - theta(1);
    if (P(1, 1) > 0.0) {
      theta(0) += P(0, 1) / P(1, 1) * shift;
      theta(2) += P(2, 1) / P(1, 1) * shift;
    }
    theta(1) = n;
    rls_.set_parameters(theta);
  }

  double c0_;
  double log_x0_ = 0.0;
  bool centred_ = false;
  double variance_scale_ = 1.0;
  ForgettingRls<3> rls_;
};

// ln F has no additive term: a force offset is not a parameter of this model.
void validate_log_rls(const EstimatorConfig& config) {
  if (config.estimate_force_offset) {
    throw std::invalid_argument(
        "estimate_force_offset: not available for rls-log (it fits ln F, where an additive force "
        "offset is not a parameter); use ukf, ukf-n or rls");
  }
}

std::unique_ptr<EstimatorBase> make_log_rls(const EstimatorConfig& config,
                                            const WarningSink& warn) {
  return std::make_unique<LogRlsEstimator>(config, warn);
}

}  // namespace

extern const Algorithm kLogRlsAlgorithm{"rls-log", true, validate_log_rls, make_log_rls};

}  // namespace grindid::estimation::detail
