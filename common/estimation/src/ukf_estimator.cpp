// "ukf": the paper's filter. State [h b] with fixed n, random walk, augmented with process and
// measurement noise (L = 5, 11 sigma points). Internally the state is [h/h0, b/b0] (h0, b0 the
// initial values) so both components are O(1); this changes no result, only conditioning.
// h and b are not constrained here (the paper's form); for a linear measurement the filter is
// the linear Kalman filter.
// With estimate_force_offset the state is [h/h0, b/b0, f0] (f0 in N; L = 7, 15 sigma points);
// without it the two-state filter is compiled exactly as before.
#include <Eigen/Core>

#include "estimate_format.hpp"
#include "estimators.hpp"
#include "fixed_exponent_prior.hpp"
#include "grindid/estimation/hunt_crossley.hpp"
#include "grindid/estimation/unscented_filter.hpp"

namespace grindid::estimation::detail {
namespace {

// N = 2: [h/h0, b/b0]; N = 3: [h/h0, b/b0, f0].
template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int N>
using Matrix = Eigen::Matrix<double, N, N>;

// g(s) = x^n h0 s_h + x^n x-dot b0 s_b (+ f0): linear in the scaled state.
template <int N>
class FixedExponentModel {
 public:
  void prepare(double xn, double velocity, double h0, double b0) {
    phi_(0) = xn * h0;
    phi_(1) = xn * velocity * b0;
    if constexpr (N == 3) phi_(2) = 1.0;
  }
  double at(const Vector<N>& s) const { return phi_.dot(s); }
  void deviations(const Vector<N>& d, double& plus, double& minus) const {
    plus = phi_.dot(d);
    minus = -plus;
  }
  bool constrain(Vector<N>&, const Matrix<N>&) const { return false; }

 private:
  Vector<N> phi_ = Vector<N>::Zero();
};

template <int N>
class UkfEstimator final : public StatefulEstimator<UkfEstimator<N>> {
  using State = Vector<N>;
  using Base = StatefulEstimator<UkfEstimator<N>>;
  using Base::config;
  using Base::detector;
  using Base::robust;
  using Fused = typename Base::Fused;

 public:
  UkfEstimator(const EstimatorConfig& c, const WarningSink& warn)
      : Base(c, warn),
        h0_(c.initial_stiffness),
        b0_(damping_scale(c)),
        filter_(fixed_exponent_initial_state<N>(c, h0_, b0_),
                fixed_exponent_initial_covariance<N>(c, h0_, b0_),
                process_sd(c, fixed_exponent_initial_state<N>(c, h0_, b0_)).cwiseAbs2(),
                square(c.force_noise_sd),
                make_sigma_weights(2 * N + 1, c.alpha, c.beta, c.kappa, warn)) {}

  // h0 and b0 come from the config, the model is prepared afresh for every sample.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a.part("ukf", self.filter_);
  }

  Estimate current() const override {
    const auto& s = filter_.state();
    const auto& P = filter_.covariance();
    Estimate e;
    e.stiffness = s(0) * h0_;
    e.damping = s(1) * b0_;
    e.exponent = config().exponent;
    e.stiffness_sd = h0_ * sd_from_variance(P(0, 0));
    e.damping_sd = b0_ * sd_from_variance(P(1, 1));
    if constexpr (N == 3) {
      e.force_offset_n = s(2);
      e.force_offset_sd = sd_from_variance(P(2, 2));
    }
    return e;
  }

  std::string summary() const override {
    const auto& c = config();
    return "ukf (paper form, n fixed = " + number(c.exponent) + "): alpha " + number(c.alpha) +
           ", beta " + number(c.beta) + ", kappa " + number(c.kappa) + ", q_h " +
           number(c.stiffness_process_rel) + ", q_b " + number(c.damping_process_rel) +
           " (relative), sigma_F " + number(c.force_noise_sd) + " N, gate " + number(c.nis_gate) +
           (N == 3 ? ", force offset q " + number(c.force_offset_process_sd) + " N" : "");
  }

  Eigen::MatrixXd parameter_covariance() const override {
    State scale = State::Ones();
    scale(0) = h0_;
    scale(1) = b0_;
    return scale.asDiagonal() * filter_.covariance() * scale.asDiagonal();
  }

  void inject_internal_covariance(const Eigen::MatrixXd& P) override {
    filter_.set_covariance(checked_square<N>(P));
  }

 protected:
  void widen(double stiffness_rel, double damping_rel) override {
    filter_.add_variance(change_sd(stiffness_rel, damping_rel, filter_.state()).cwiseAbs2());
  }

  Estimate fuse(const ContactMeasurement& m, Fused& outcome) override {
    filter_.set_process_sd(process_sd(config(), filter_.state()));
    filter_.set_change_sd(change_sd(1.0, 1.0, filter_.state()));
    const double xn = penetration_power(m.penetration_m, config().exponent);
    model_.prepare(xn, m.velocity_mps, h0_, b0_);
    const UnscentedStep step = filter_.update(model_, m.force_n, robust(), detector());
    return this->report(step, step.predicted, step.innovation, xn * m.velocity_mps, outcome);
  }

 private:
  // The relative random walk (estimator.hpp) in the scaled state.
  static State process_sd(const EstimatorConfig& c, const State& s) {
    State sd;
    sd(0) = c.stiffness_process_rel * relative_scale(s(0));
    sd(1) = c.damping_process_rel * relative_scale(s(1));
    if constexpr (N == 3) sd(2) = c.force_offset_process_sd;
    return sd;
  }

  // How h and b move at a change (a new contact, a detected shift): by the same relative
  // amount; f0 is a property of the sensor, not of the contact.
  static State change_sd(double stiffness_rel, double damping_rel, const State& s) {
    State sd = State::Zero();
    sd(0) = stiffness_rel * relative_scale(s(0));
    sd(1) = damping_rel * relative_scale(s(1));
    return sd;
  }

  double h0_;
  double b0_;
  FixedExponentModel<N> model_;
  UnscentedFilter<N> filter_;
};

std::unique_ptr<EstimatorBase> make_ukf(const EstimatorConfig& config, const WarningSink& warn) {
  if (config.estimate_force_offset) return std::make_unique<UkfEstimator<3>>(config, warn);
  return std::make_unique<UkfEstimator<2>>(config, warn);
}

}  // namespace

extern const Algorithm kUkfAlgorithm{"ukf", false, nullptr, make_ukf};

}  // namespace grindid::estimation::detail
