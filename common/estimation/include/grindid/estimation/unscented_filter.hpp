// The unscented Kalman filter of the paper (eqs. 14-29) for a parameter vector X that follows a
// random walk, X_k+1 = X_k + v_k, observed through one scalar nonlinear measurement
// F_k = g(X_k) + e_k. The state is augmented with the process and the measurement noise,
// X^a = [X v e] (eq. 14), so L = 2N + 1 and 2L + 1 sigma points are drawn from
// P^a = diag(P, Q, R) (eq. 18). One engine serves every measurement model (template parameter).
//
// Numerics (see sigma_points.hpp): everything is computed from deviations d_i = chi_i - chi_0,
// and the model returns g(chi_0 + d) - g(chi_0) directly, so neither the ~1e5 weights nor a
// difference of two nearly equal forces costs digits. For a linear g the filter reproduces the
// linear Kalman filter to rounding. The covariance update is P = P- - K P_ff K^T (eq. 29 has the
// sign misprinted). Fixed-size Eigen types: an update performs no heap allocation.
//
// A Model provides
//   double at(const Vector& x)                         g at the prior mean (may cache),
//   void deviations(const Vector& d, double& plus, double& minus) const
//                                                      g(x + d) - g(x) and g(x - d) - g(x),
//   bool constrain(Vector& x, const Matrix& P) const   project onto the admissible set.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "grindid/estimation/change_detector.hpp"
#include "grindid/estimation/covariance.hpp"
#include "grindid/estimation/robust_update.hpp"
#include "grindid/estimation/sigma_points.hpp"

namespace grindid::estimation {

struct UnscentedStep {
  double predicted = 0.0;   // F-, eq. 24
  double innovation = 0.0;  // F - F-
  double variance = 0.0;    // P_ff, eq. 25
  double nis = 0.0;
  double normalised = 0.0;  // innovation / sqrt(variance)
  bool fused = false;
  bool gated = false;         // NIS above the gate: not fused (time update kept)
  bool downweighted = false;  // Huber: innovation beyond the threshold, variance inflated
  bool reopened = false;      // the change detector fired: covariance reopened, sample fused
  bool repaired = false;      // P was not PD (or not finite) and was repaired
};

template <int N>
class UnscentedFilter {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  static constexpr int kAugmentedDimension = 2 * N + 1;

  UnscentedFilter(const Vector& x0, const Matrix& P0, const Vector& process_variance,
                  double measurement_variance, const SigmaWeights& weights)
      : x_(x0),
        P_(P0),
        P0_(P0),
        process_sd_(process_variance.cwiseSqrt()),
        change_sd_(process_sd_),
        measurement_sd_(std::sqrt(measurement_variance)),
        w_(weights) {}

  const Vector& state() const { return x_; }
  const Matrix& covariance() const { return P_; }
  // Test hook and external resets; the next update repairs a matrix that is not PD.
  void set_covariance(const Matrix& P) { P_ = P; }
  void set_state(const Vector& x) { x_ = x; }
  // Widens the prior: P += diag(variance) (a new contact, see EstimatorBase).
  void add_variance(const Vector& variance) { P_.diagonal() += variance; }
  // For process noise that depends on the state (a random walk of h seen in ln h).
  void set_process_variance(const Vector& process_variance) {
    process_sd_ = process_variance.cwiseSqrt();
  }
  // The same, given the standard deviations (no square roots on the per-update path).
  void set_process_sd(const Vector& process_sd) { process_sd_ = process_sd; }
  // The shape of a detected change: the covariance is reopened along diag(change_sd^2), scaled
  // to explain the detected shift. Defaults to the process noise; a long-memory tuning (tiny
  // walks) should say how the parameters move at a change instead, or the reopening goes
  // almost wholly to whichever parameter happens to have the largest walk.
  void set_change_sd(const Vector& change_sd) { change_sd_ = change_sd; }

  // The state, its covariance and the walks last set (state_archive.hpp); P0, the noise and the
  // weights come from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("x", self.x_);
    a("P", self.P_);
    a("process_sd", self.process_sd_);
    a("change_sd", self.change_sd_);
  }

  // One time + measurement update with the force z, screened by `robust` (robust_update.hpp):
  // gate, Huber weight, and the change detector that reopens P by the size of a detected shift.
  template <class Model>
  UnscentedStep update(Model& model, double z, const RobustUpdate& robust,
                       ChangeDetector& detector) {
    UnscentedStep step;
    Matrix lower;
    step.repaired = cholesky_or_repair<N>(P_, P0_, lower);

    const double g0 = model.at(x_);
    Moments mom = propagate(model, lower);
    step.predicted = g0 + mom.mean_offset;
    step.innovation = z - step.predicted;
    step.variance = mom.pff;
    // One division and one square root for both.
    step.normalised = step.innovation / std::sqrt(mom.pff);
    step.nis = step.normalised * step.normalised;

    if (detector.observe(step.normalised, step.innovation)) {
      // The innovations have been off to one side for longer than any burst: the parameters
      // moved. Widen P along the change shape until the detected shift is one predicted sd;
      // parameters outside the shape (n, a sensor offset) keep their information. With no
      // shape the whole P is scaled instead.
      const double shift = detector.shift();
      const double needed = std::max(shift * shift - mom.pff, 0.0);
      const double seen = change_visibility(model);
      if (seen > 0.0) {
        P_.diagonal() += std::clamp(needed / seen, 0.0, 1.0e12) * change_sd_.cwiseAbs2();
      } else {
        const double factor =
            mom.pff_state > 0.0 ? std::clamp(1.0 + needed / mom.pff_state, 1.0, 1.0e12) : 1.0;
        P_ *= factor;
      }
      cholesky_or_repair<N>(P_, P0_, lower);
      mom = propagate(model, lower);
      step.predicted = g0 + mom.mean_offset;
      step.innovation = z - step.predicted;
      step.variance = mom.pff;
      step.normalised = step.innovation / std::sqrt(mom.pff);
      step.nis = step.normalised * step.normalised;
      step.reopened = true;
    } else if (robust.gated(step.nis)) {
      P_ = mom.pxx;  // the time update is kept
      step.gated = true;
      return step;
    }
    const double weight = robust.variance_inflation(step.nis);
    step.downweighted = weight > 1.0;
    const double pff = mom.pff * weight;

    const Vector gain = mom.pxf / pff;                        // eq. 27
    const Vector updated = x_ + gain * step.innovation;       // eq. 28
    Matrix posterior = mom.pxx - gain * mom.pxf.transpose();  // P- - K P_ff K^T
    symmetrize<N>(posterior);
    if (!updated.allFinite() || !posterior.allFinite()) {
      P_ = mom.pxx;
      step.repaired = true;
      return step;
    }
    x_ = updated;
    P_ = posterior;
    model.constrain(x_, P_);
    step.fused = true;
    return step;
  }

 private:
  // Predicted-force variance that one unit of the change shape adds (the same sigma-point
  // reading as the process columns); only evaluated when a change is detected.
  template <class Model>
  double change_visibility(const Model& model) const {
    double seen = 0.0;
    double plus = 0.0;
    double minus = 0.0;
    for (int j = 0; j < N; ++j) {
      if (change_sd_(j) == 0.0) continue;
      Vector d = Vector::Zero();
      d(j) = w_.sqrt_spread * change_sd_(j);
      model.deviations(d, plus, minus);
      seen += w_.weight * (plus * plus + minus * minus);
    }
    return seen;
  }

  struct Moments {
    Matrix pxx = Matrix::Zero();  // eq. 22
    Vector pxf = Vector::Zero();  // eq. 26
    double pff = 0.0;             // eq. 25
    double pff_state = 0.0;       // parts of pff from the state, process and noise columns
    double pff_process = 0.0;
    double pff_noise = 0.0;
    double mean_offset = 0.0;  // F- - g(chi_0)
  };

  // Sigma points come in pairs +-sqrt(c) * (column j of sqrt(P^a)). sqrt(P^a) is block diagonal
  // (Cholesky of P, sqrt of the diagonal Q, sqrt R), so the process and noise columns touch a
  // single component each. The random walk maps each point to x + d_x + d_v, whose symmetric
  // pairs have zero mean offset: X- = X exactly.
  template <class Model>
  Moments propagate(const Model& model, const Matrix& lower) const {
    Moments m;
    const double w = w_.weight;
    const double s = w_.sqrt_spread;
    double plus = 0.0;
    double minus = 0.0;
    double offset = 0.0;
    auto accumulate = [&](const Vector& d, double& part) {
      model.deviations(d, plus, minus);
      m.pxx.noalias() += (2.0 * w) * d * d.transpose();
      m.pxf += (w * (plus - minus)) * d;
      part += w * (plus * plus + minus * minus);
      offset += w * (plus + minus);
    };
    for (int j = 0; j < N; ++j) {
      const Vector d = s * lower.col(j);
      accumulate(d, m.pff_state);
    }
    for (int j = 0; j < N; ++j) {
      if (process_sd_(j) == 0.0) continue;
      Vector d = Vector::Zero();
      d(j) = s * process_sd_(j);
      accumulate(d, m.pff_process);
    }
    // Additive measurement noise: g(x, e) = g(x) + e, so the pair is +-sqrt(c) sigma_e.
    const double de = s * measurement_sd_;
    m.pff_noise = w * 2.0 * de * de;
    m.mean_offset = offset;
    m.pff = m.pff_state + m.pff_process + m.pff_noise + w_.second_order_gain * offset * offset;
    m.pff = std::max(m.pff, m.pff_noise);  // never below R, whatever beta does
    return m;
  }

  Vector x_;
  Matrix P_;
  Matrix P0_;
  Vector process_sd_;
  Vector change_sd_;
  double measurement_sd_;
  SigmaWeights w_;
};

}  // namespace grindid::estimation
