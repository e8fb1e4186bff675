// Recursive least squares with exponential forgetting for y = phi^T theta + e, in covariance
// (Kalman) form: P is the parameter covariance for the configured noise variance r, so
//   P- = forget(P),  s = r + phi^T P- phi,  K = P- phi / s,  theta += K (y - phi^T theta),
//   P = P- - K phi^T P-.
// With uniform forgetting P- = P / lambda this is exactly the textbook RLS
// (P_rls = P / r: K = P_rls phi / (lambda + phi^T P_rls phi)).
//
// Two forgetting modes:
//  * kUniform: P- = P / lambda (all parameters forget together; rls).
//  * kPerParameter: P- = P + diag((1/lambda_i - 1) P_ii). Each parameter's variance grows at its
//    own rate, i.e. parameter i is treated as drifting with its own memory 1/(1 - lambda_i), and
//    a parameter with lambda_i = 1 keeps its information (rls-log: n is kept while ln h is
//    forgotten quickly). Unlike scaling rows and columns, adding to the diagonal does not depend
//    on how the other parameters are parametrized.
// Wind-up guard (bounded trace): forgetting never lifts trace(P) above max_trace. When the
// excitation vanishes P would otherwise grow as lambda^-k and the first informative sample would
// make a huge jump. If trace(P) is already above the bound (large initial P), forgetting pauses.
// Fixed-size Eigen types: no heap allocation.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "grindid/estimation/change_detector.hpp"
#include "grindid/estimation/covariance.hpp"
#include "grindid/estimation/robust_update.hpp"

namespace grindid::estimation {

enum class ForgettingMode { kUniform, kPerParameter };

struct RlsStep {
  double predicted = 0.0;   // phi^T theta (a priori)
  double innovation = 0.0;  // y - predicted
  double variance = 0.0;    // s = r + phi^T P- phi
  double nis = 0.0;
  double normalised = 0.0;  // innovation / sqrt(variance)
  bool fused = false;
  bool gated = false;
  bool downweighted = false;  // Huber weight applied (robust_update.hpp)
  bool reopened = false;      // change detected: covariance reopened by the shift, sample fused
  bool repaired = false;
};

template <int N>
class ForgettingRls {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  ForgettingRls(const Vector& theta0, const Matrix& P0, const Vector& forgetting,
                ForgettingMode mode, double max_trace)
      : theta_(theta0), P_(P0), P0_(P0), mode_(mode), max_trace_(max_trace) {
    inflation_ = forgetting.cwiseInverse().array() - 1.0;
    uniform_inverse_ = 1.0 / forgetting(0);
  }

  const Vector& parameters() const { return theta_; }
  // Uniform mode: how the parameters move at a detected change, as relative sds (1 for h and
  // b: both by the same relative amount; 0 for what keeps its information). Unset, the
  // reopening goes along the regressor only.
  void set_relative_change(const Vector& relative) { relative_change_ = relative; }
  const Matrix& covariance() const { return P_; }
  void set_covariance(const Matrix& P) { P_ = P; }
  void set_parameters(const Vector& theta) { theta_ = theta; }
  // Widens the prior: P += diag(variance) (a new contact, see EstimatorBase).
  void add_variance(const Vector& variance) { P_.diagonal() += variance; }
  // Linear change of parameters theta' = J theta (used to re-centre a regressor).
  void transform(const Matrix& J) {
    theta_ = (J * theta_).eval();
    P_ = (J * P_ * J.transpose()).eval();
    P0_ = (J * P0_ * J.transpose()).eval();
  }

  // The parameters, their covariance and the repair fallback, which transform() moves
  // (state_archive.hpp); forgetting and the reopening shape come from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("theta", self.theta_);
    a("P", self.P_);
    a("P0", self.P0_);
  }

  // The hot path is kept small enough to be inlined into the estimators; the rare paths
  // (repair, reopening at a detected change) are out of line.
  __attribute__((always_inline)) RlsStep update(const Vector& phi, double y, double r,
                                                const RobustUpdate& robust,
                                                ChangeDetector& detector) {
    RlsStep step;
    if (!is_positive_definite<N>(P_)) {
      repair();
      step.repaired = true;
    }
    Matrix prior = forget(P_);
    Vector pphi = prior * phi;
    double explained = phi.dot(pphi);
    step.predicted = phi.dot(theta_);
    step.innovation = y - step.predicted;
    step.variance = r + explained;
    // One division for the NIS, the normalised innovation and (unweighted) the gain, and a
    // square root independent of it (the two overlap in the divider, this update's bottleneck:
    // sqrt(1 / s) after 1 / s would wait for it).
    const double sd = std::sqrt(step.variance);
    double inverse = 1.0 / step.variance;
    step.nis = step.innovation * step.innovation * inverse;
    step.normalised = step.innovation * sd * inverse;
    if (detector.observe(step.normalised, step.innovation)) {
      reopen(phi, r, detector.shift(), prior, pphi, step);
      inverse = 1.0 / step.variance;
    } else if (robust.gated(step.nis)) {
      P_ = prior;
      step.gated = true;
      return step;
    }
    const double weight = robust.variance_inflation(step.nis);
    step.downweighted = weight > 1.0;
    if (step.downweighted) inverse = 1.0 / (step.variance * weight);
    const Vector updated = theta_ + pphi * (inverse * step.innovation);
    // prior - K phi^T prior = prior - (P phi)(P phi)^T / s: each entry is computed from the same
    // two factors in either order, so P stays exactly symmetric without averaging.
    const Matrix posterior = prior - (pphi * pphi.transpose()) * inverse;
    if (!std::isfinite(updated.sum() + posterior.trace())) {
      P_ = prior;
      step.repaired = true;
      return step;
    }
    theta_ = updated;
    P_ = posterior;
    step.fused = true;
    return step;
  }

 private:
  // P lost positive definiteness (or finiteness): the nearest PD matrix, else P0.
  __attribute__((noinline)) void repair() {
    Matrix unused;
    cholesky_or_repair<N>(P_, P0_, unused);
  }

  // The parameters moved: reopen the covariance just enough for the detected shift to be one
  // predicted sd (how, per forgetting mode, below), and recompute the step's prediction
  // variance. The wind-up bound does not apply here: the shift says how much the parameters
  // are now unknown.
  __attribute__((noinline)) void reopen(const Vector& phi, double r, double shift, Matrix& prior,
                                        Vector& pphi, RlsStep& step) const {
    const double needed = std::max(shift * shift - step.variance, 0.0);
    if (mode_ == ForgettingMode::kUniform || !(inflation_.maxCoeff() > 0.0)) {
      // Uniform: along the relative change shape when one is set (its variances scaled to
      // explain the shift); otherwise the smallest reopening that explains it, variance added
      // along the regressor only (phi^T dP phi = needed). Scaling all of P instead also
      // reopened the directions this sample does not see (b, when x-dot is small), which then
      // wandered far off at the end of a contact on fused rig data.
      const Vector shape =
          relative_change_.cwiseProduct(theta_.cwiseAbs().cwiseMax(1.0e-3)).cwiseAbs2();
      const double seen = phi.cwiseAbs2().dot(shape);
      const double norm2 = phi.squaredNorm();
      if (seen > 0.0) {
        prior.diagonal() += (needed / seen) * shape;
      } else if (norm2 > 0.0) {
        prior += (needed / (norm2 * norm2)) * (phi * phi.transpose());
      }
    } else {
      // Per parameter: the variance goes to the parameters that can explain the shift, each
      // in proportion to its forgetting growth g_i and to how much this sample sees it
      // (phi_i^2): dP_ii = needed g_i^2 phi_i^2 / sum_j g_j^2 phi_j^4, the smallest such
      // increase in the metric of g. A parameter with lambda = 1 (g = 0) keeps its
      // information, and one the sample barely sees (b/h when x-dot is small) is not reopened
      // to explain a shift it cannot explain.
      const Vector growth = inflation_.cwiseProduct(prior.diagonal());
      const Vector share = growth.cwiseProduct(phi.cwiseAbs2());
      const double norm = share.cwiseAbs2().sum();
      if (norm > 0.0) prior.diagonal() += (needed / norm) * share.cwiseProduct(growth);
    }
    pphi = prior * phi;
    const double explained = phi.dot(pphi);
    step.variance = r + explained;
    step.nis = step.innovation * step.innovation / step.variance;
    step.normalised = step.innovation / std::sqrt(step.variance);
    step.reopened = true;
  }

  Matrix forget(const Matrix& P) const {
    const double trace = P.trace();
    if (mode_ == ForgettingMode::kUniform) {
      // Usually trace / lambda stays below the bound: no division on the common path.
      if (trace * uniform_inverse_ <= max_trace_) return P * uniform_inverse_;
      return trace >= max_trace_ ? P : Matrix(P * (max_trace_ / trace));
    }
    const Vector added = inflation_.cwiseProduct(P.diagonal());
    const double growth = added.sum();
    Matrix prior = P;
    if (trace + growth <= max_trace_) {
      prior.diagonal() += added;
    } else if (trace < max_trace_ && growth > 0.0) {
      prior.diagonal() += ((max_trace_ - trace) / growth) * added;
    }
    return prior;
  }

  Vector theta_;
  Matrix P_;
  Matrix P0_;
  ForgettingMode mode_;
  Vector relative_change_ = Vector::Zero();
  double max_trace_;
  Vector inflation_;
  double uniform_inverse_ = 1.0;
};

}  // namespace grindid::estimation
