// "rls": recursive least squares on F = [x^n, x^n x-dot] . [h, b] with n fixed and textbook
// exponential forgetting (forgetting_factor). Regressors are scaled by the initial h0, b0, so
// the parameters are h/h0 and b/b0 (both O(1)) and max_covariance_trace is in relative
// variances. P is kept in covariance form for the configured noise variance sigma_F^2; the
// reported sds use P scaled by the noise variance the residuals show (an exponentially
// weighted mean of the NIS, same memory as the forgetting), so they stay honest when
// force_noise_sd is off. NIS = e^2 / (sigma_F^2 + phi^T P- phi) with the a-priori residual e.
// With estimate_force_offset the regressor gains a constant 1 for the offset f0 (in N): the
// forgetting applies to it as to h and b, and its variance also grows by
// force_offset_process_sd^2 per sample (a random walk). Without it the two-parameter filter is
// compiled as before.
#include <Eigen/Core>

#include "estimate_format.hpp"
#include "estimators.hpp"
#include "fixed_exponent_prior.hpp"
#include "grindid/estimation/hunt_crossley.hpp"
#include "grindid/estimation/rls_filter.hpp"

namespace grindid::estimation::detail {
namespace {

// N = 2: [h/h0, b/b0]; N = 3: [h/h0, b/b0, f0].
template <int N>
using Vector = Eigen::Matrix<double, N, 1>;

template <int N>
class RlsEstimator final : public StatefulEstimator<RlsEstimator<N>> {
  using Params = Vector<N>;
  using Base = StatefulEstimator<RlsEstimator<N>>;
  using Base::config;
  using Base::detector;
  using Base::robust;
  using Fused = typename Base::Fused;

 public:
  RlsEstimator(const EstimatorConfig& c, const WarningSink& warn)
      : Base(c, warn),
        h0_(c.initial_stiffness),
        b0_(damping_scale(c)),
        noise_variance_(c.force_noise_sd * c.force_noise_sd),
        rls_(fixed_exponent_initial_state<N>(c, h0_, b0_),
             fixed_exponent_initial_covariance<N>(c, h0_, b0_),
             Params::Constant(c.forgetting_factor), ForgettingMode::kUniform,
             c.max_covariance_trace) {
    if constexpr (N == 3) offset_walk_(2) = square(c.force_offset_process_sd);
    Params relative_change = Params::Ones();         // h and b by the same relative amount
    if constexpr (N == 3) relative_change(2) = 0.0;  // f0 is the sensor's, not the contact's
    rls_.set_relative_change(relative_change);
  }

  // The noise scale the residuals show and the filter; the rest comes from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("variance_scale", self.variance_scale_);
    a.part("rls", self.rls_);
  }

  Estimate current() const override {
    const auto& theta = rls_.parameters();
    const auto& P = rls_.covariance();
    Estimate e;
    e.stiffness = theta(0) * h0_;
    e.damping = theta(1) * b0_;
    e.exponent = config().exponent;
    // Both square roots in one instruction (the divider is this update's bottleneck); the same
    // values as sd_from_variance of each.
    const Eigen::Array2d sd = (Eigen::Array2d(P(0, 0), P(1, 1)) * variance_scale_).max(0.0).sqrt();
    e.stiffness_sd = h0_ * sd(0);
    e.damping_sd = b0_ * sd(1);
    if constexpr (N == 3) {
      e.force_offset_n = theta(2);
      e.force_offset_sd = sd_from_variance(P(2, 2) * variance_scale_);
    }
    return e;
  }

  std::string summary() const override {
    const auto& c = config();
    return "rls (n fixed = " + number(c.exponent) + "): forgetting " + number(c.forgetting_factor) +
           ", max trace " + number(c.max_covariance_trace) + ", sigma_F " +
           number(c.force_noise_sd) + " N, gate " + number(c.nis_gate) +
           (N == 3 ? ", force offset q " + number(c.force_offset_process_sd) + " N" : "");
  }

  Eigen::MatrixXd parameter_covariance() const override {
    Params scale = Params::Ones();
    scale(0) = h0_;
    scale(1) = b0_;
    return variance_scale_ * (scale.asDiagonal() * rls_.covariance() * scale.asDiagonal());
  }

  void inject_internal_covariance(const Eigen::MatrixXd& P) override {
    rls_.set_covariance(checked_square<N>(P));
  }

 protected:
  void widen(double stiffness_rel, double damping_rel) override {
    const Params& theta = rls_.parameters();
    Params variance = Params::Zero();  // f0 is a property of the sensor, not of the contact
    variance(0) = square(stiffness_rel * relative_scale(theta(0)));
    variance(1) = square(damping_rel * relative_scale(theta(1)));
    rls_.add_variance(variance);
  }

  Estimate fuse(const ContactMeasurement& m, Fused& outcome) override {
    const double xn = penetration_power(m.penetration_m, config().exponent);
    Params phi;
    phi(0) = xn * h0_;
    phi(1) = xn * m.velocity_mps * b0_;
    if constexpr (N == 3) {
      phi(2) = 1.0;
      rls_.add_variance(offset_walk_);
    }
    const RlsStep step = rls_.update(phi, m.force_n, noise_variance_, robust(), detector());
    if (step.fused) {
      const double lambda = config().forgetting_factor;
      variance_scale_ = lambda * variance_scale_ + (1.0 - lambda) * step.nis;
    }
    return this->report(step, step.predicted, step.innovation, xn * m.velocity_mps, outcome);
  }

 private:
  double h0_;
  double b0_;
  double noise_variance_;
  double variance_scale_ = 1.0;          // estimated / configured noise variance
  Params offset_walk_ = Params::Zero();  // per-sample variance growth of f0 (N = 3)
  ForgettingRls<N> rls_;
};

std::unique_ptr<EstimatorBase> make_rls(const EstimatorConfig& config, const WarningSink& warn) {
  if (config.estimate_force_offset) return std::make_unique<RlsEstimator<3>>(config, warn);
  return std::make_unique<RlsEstimator<2>>(config, warn);
}

}  // namespace

extern const Algorithm kRlsAlgorithm{"rls", false, nullptr, make_rls};

}  // namespace grindid::estimation::detail
