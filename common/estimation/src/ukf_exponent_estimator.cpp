// "ukf-n": the same filter with the exponent in the state and the full nonlinear measurement
// F = h x^n + b x^n x-dot (augmented L = 7, 15 sigma points).
// Internal state s = [ln(h/h0), b/b0, n], h0 and b0 the initial values: all three are O(1)
// although h ~ 1e4..1e6, b ~ 1e2..1e4 and n ~ 1. Filtering ln h rather than h has a second,
// decisive reason: h and n are only identified together along the ridge h x^n = F, which is
// the curved line h = F x^-n in (h, n) but the straight line ln h + n ln x = ln F in (ln h, n).
// A Gaussian represents the straight ridge well; on the curved one, started at n = 1 for a
// true n = 1.5, the filter could collapse onto the wrong part of the ridge and stay there.
// ln h also keeps h > 0. The relative random walk of h (stiffness_process_rel) is a walk of
// ln h.
// Constraints (after each update): n is clamped to [exponent_min, exponent_max]; when it is,
// ln h and b move along their covariance with n (their conditional mean given n at the bound),
// so the predicted force stays consistent. b is kept above 1e-9 b0.
// Cost: ln x once per update; x^n and e^(ln h) at the mean once; each sigma-point pair whose
// n or ln h differs from the mean costs one expm1 per differing component (the mirrored point
// follows from the same expm1), the others none.
// With estimate_force_offset the state gains f0 in N ([ln(h/h0), b/b0, n, f0], L = 9, 19 sigma
// points), which enters g additively; without it the three-state filter is compiled as before.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "estimate_format.hpp"
#include "estimators.hpp"
#include "grindid/estimation/hunt_crossley.hpp"
#include "grindid/estimation/unscented_filter.hpp"

namespace grindid::estimation::detail {
namespace {

// N = 3: [ln(h/h0), b/b0, n]; N = 4: [ln(h/h0), b/b0, n, f0].
template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int N>
using Matrix = Eigen::Matrix<double, N, N>;

constexpr double kPositiveFloor = 1.0e-9;  // b in units of b0

// e^d - 1 for the point at +d and at -d, from one expm1.
inline void expm1_pair(double d, double& plus, double& minus) {
  plus = std::expm1(d);
  minus = -plus / (1.0 + plus);
}

template <int N>
class ExponentModel {
  using State = Vector<N>;
  using StateMatrix = Matrix<N>;

 public:
  ExponentModel(double h0, double b0, double n_min, double n_max)
      : h0_(h0), b0_(b0), n_min_(n_min), n_max_(n_max) {}

  void prepare(double penetration, double velocity) {
    log_x_ = std::log(penetration);
    b_coefficient_ = b0_ * velocity;
  }

  // Caches x^n, h and b x-dot at the mean for deviations().
  double at(const State& s) {
    xn_ = std::exp(s(2) * log_x_);
    stiffness_ = h0_ * std::exp(s(0));
    damping_force_ = b_coefficient_ * s(1);
    if constexpr (N == 4) return xn_ * (stiffness_ + damping_force_) + s(3);
    return xn_ * (stiffness_ + damping_force_);
  }

  // With H = h, B = b x-dot at the mean and dB the deviation of B:
  //   g(s + d) - g(s) = x^n [ (x^dn - 1)(H e^du + B + dB) + H (e^du - 1) + dB ]
  // and the mirrored point with -d; x^dn - 1 and e^du - 1 come from expm1, so no difference of
  // two nearly equal forces is ever formed.
  void deviations(const State& d, double& plus, double& minus) const {
    const double db = b_coefficient_ * d(1);
    double eu_plus = 0.0;
    double eu_minus = 0.0;
    if (d(0) != 0.0) expm1_pair(d(0), eu_plus, eu_minus);
    double xn_plus = 0.0;
    double xn_minus = 0.0;
    if (d(2) != 0.0) expm1_pair(d(2) * log_x_, xn_plus, xn_minus);
    const double h_plus = stiffness_ * eu_plus;    // h e^du - h
    const double h_minus = stiffness_ * eu_minus;  // h e^-du - h
    plus = xn_ * (xn_plus * (stiffness_ + h_plus + damping_force_ + db) + h_plus + db);
    minus = xn_ * (xn_minus * (stiffness_ + h_minus + damping_force_ - db) + h_minus - db);
    if constexpr (N == 4) {
      plus += d(3);
      minus -= d(3);
    }
  }

  bool constrain(State& s, const StateMatrix& P) const {
    bool changed = false;
    const double n = std::clamp(s(2), n_min_, n_max_);
    if (n != s(2)) {
      const double shift = n - s(2);
      if (P(2, 2) > 0.0) {
        s(0) += P(0, 2) / P(2, 2) * shift;
        s(1) += P(1, 2) / P(2, 2) * shift;
        if constexpr (N == 4) s(3) += P(3, 2) / P(2, 2) * shift;
      }
      s(2) = n;
      changed = true;
    }
    if (!(s(1) >= kPositiveFloor)) {
      s(1) = kPositiveFloor;
      changed = true;
    }
    return changed;
  }

 private:
  double h0_;
  double b0_;
  double n_min_;
  double n_max_;
  double log_x_ = 0.0;
  double b_coefficient_ = 0.0;
  double xn_ = 0.0;
  double stiffness_ = 0.0;
  double damping_force_ = 0.0;
};

template <int N>
Vector<N> initial_state(const EstimatorConfig& c, double b0) {
  Vector<N> s = Vector<N>::Zero();  // ln(h/h0) = 0, f0 = 0
  s(1) = std::max(c.initial_damping / b0, kPositiveFloor);
  s(2) = c.exponent;
  return s;
}

template <int N>
Matrix<N> initial_covariance(const EstimatorConfig& c, double h0, double b0) {
  Vector<N> variance;
  variance(0) = square(c.initial_stiffness_sd / h0);
  variance(1) = square(c.initial_damping_sd / b0);
  variance(2) = square(c.initial_exponent_sd);
  if constexpr (N == 4) variance(3) = square(c.initial_force_offset_sd);
  return variance.asDiagonal();
}

template <int N>
class UkfExponentEstimator final : public StatefulEstimator<UkfExponentEstimator<N>> {
  using State = Vector<N>;
  using Base = StatefulEstimator<UkfExponentEstimator<N>>;
  using Base::config;
  using Base::detector;
  using Base::robust;
  using Fused = typename Base::Fused;

 public:
  UkfExponentEstimator(const EstimatorConfig& c, const WarningSink& warn)
      : Base(c, warn),
        h0_(c.initial_stiffness),
        b0_(damping_scale(c)),
        model_(h0_, b0_, c.exponent_min, c.exponent_max),
        filter_(initial_state<N>(c, b0_), initial_covariance<N>(c, h0_, b0_),
                process_sd(c, c.initial_damping / b0_).cwiseAbs2(), square(c.force_noise_sd),
                make_sigma_weights(2 * N + 1, c.alpha, c.beta, c.kappa, warn)) {}

  // h0 and b0 come from the config; the model's caches are refilled for every sample.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a.part("ukf", self.filter_);
  }

  Estimate current() const override {
    const auto& s = filter_.state();
    const auto& P = filter_.covariance();
    Estimate e;
    e.stiffness = h0_ * std::exp(s(0));
    e.damping = s(1) * b0_;
    e.exponent = s(2);
    e.stiffness_sd = e.stiffness * sd_from_variance(P(0, 0));  // delta method
    e.damping_sd = b0_ * sd_from_variance(P(1, 1));
    e.exponent_sd = sd_from_variance(P(2, 2));
    if constexpr (N == 4) {
      e.force_offset_n = s(3);
      e.force_offset_sd = sd_from_variance(P(3, 3));
    }
    return e;
  }

  std::string summary() const override {
    const auto& c = config();
    return "ukf-n (n estimated in [" + number(c.exponent_min) + ", " + number(c.exponent_max) +
           "]): alpha " + number(c.alpha) + ", beta " + number(c.beta) + ", kappa " +
           number(c.kappa) + ", q_h " + number(c.stiffness_process_rel) + ", q_b " +
           number(c.damping_process_rel) + " (relative), q_n " + number(c.exponent_process_sd) +
           ", sigma_F " + number(c.force_noise_sd) + " N, gate " + number(c.nis_gate) +
           (N == 4 ? ", force offset q " + number(c.force_offset_process_sd) + " N" : "");
  }

  Eigen::MatrixXd parameter_covariance() const override {
    State jacobian = State::Ones();
    jacobian(0) = h0_ * std::exp(filter_.state()(0));
    jacobian(1) = b0_;
    return jacobian.asDiagonal() * filter_.covariance() * jacobian.asDiagonal();
  }

  void inject_internal_covariance(const Eigen::MatrixXd& P) override {
    filter_.set_covariance(checked_square<N>(P));
  }

 protected:
  void widen(double stiffness_rel, double damping_rel) override {
    filter_.add_variance(change_sd(stiffness_rel, damping_rel, filter_.state()(1)).cwiseAbs2());
  }

  Estimate fuse(const ContactMeasurement& m, Fused& outcome) override {
    filter_.set_process_sd(process_sd(config(), filter_.state()(1)));
    filter_.set_change_sd(change_sd(1.0, 1.0, filter_.state()(1)));
    model_.prepare(m.penetration_m, m.velocity_mps);
    const UnscentedStep step = filter_.update(model_, m.force_n, robust(), detector());
    // The damping regressor with the n of the update (the estimate after it).
    Estimate e = this->report(step, step.predicted, step.innovation, 0.0, outcome);
    outcome.damping_regressor = penetration_power(m.penetration_m, e.exponent) * m.velocity_mps;
    return e;
  }

 private:
  // Random walk of [ln h, b/b0, n] per sample; a relative walk of h is a walk of ln h.
  static State process_sd(const EstimatorConfig& c, double scaled_damping) {
    State sd;
    sd(0) = c.stiffness_process_rel;
    sd(1) = c.damping_process_rel * relative_scale(scaled_damping);
    sd(2) = c.exponent_process_sd;
    if constexpr (N == 4) sd(3) = c.force_offset_process_sd;
    return sd;
  }

  // How h and b move at a change (a new contact, a detected shift): by the same relative
  // amount (ln h by its relative sd); n, a material constant, and f0, the sensor's, keep their
  // information.
  static State change_sd(double stiffness_rel, double damping_rel, double scaled_damping) {
    State sd = State::Zero();
    sd(0) = stiffness_rel;
    sd(1) = damping_rel * relative_scale(scaled_damping);
    return sd;
  }

  double h0_;
  double b0_;
  ExponentModel<N> model_;
  UnscentedFilter<N> filter_;
};

std::unique_ptr<EstimatorBase> make_ukf_exponent(const EstimatorConfig& config,
                                                 const WarningSink& warn) {
  if (config.estimate_force_offset) return std::make_unique<UkfExponentEstimator<4>>(config, warn);
  return std::make_unique<UkfExponentEstimator<3>>(config, warn);
}

}  // namespace

extern const Algorithm kUkfExponentAlgorithm{"ukf-n", true, nullptr, make_ukf_exponent};

}  // namespace grindid::estimation::detail
