// What every estimator shares: input screening (non-finite, saturated, no contact), the
// bookkeeping of flags and counters, the robust-update settings, the change detector, the
// innovation monitors (NIS, whiteness), and warnings about covariance repairs.
// Algorithms implement fuse() and the state accessors.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "grindid/estimation/change_detector.hpp"
#include "grindid/estimation/damping_shift_detector.hpp"
#include "grindid/estimation/estimator.hpp"
#include "grindid/estimation/nis_monitor.hpp"
#include "grindid/estimation/robust_update.hpp"
#include "grindid/estimation/state_archive.hpp"
#include "grindid/estimation/whiteness_monitor.hpp"

namespace grindid::estimation {

class EstimatorBase : public Estimator {
 public:
  EstimatorBase(EstimatorConfig config, WarningSink warn);

  // Screens the measurement, then calls fuse(). Non-finite input, a force at the rail
  // (force_saturation_n) and samples outside contact leave the state untouched.
  Estimate update(const ContactMeasurement& measurement) final;

  const EstimatorCounters& counters() const final { return counters_; }
  const EstimatorConfig& config() const final { return config_; }

  // The shared part (this class's fields) and then the algorithm's (save_filter etc.).
  EstimatorState save_state() const final;
  void restore_state(const EstimatorState& state) final;

  // Parameter covariance in physical units, order [h b] or [h b n]. For diagnostics and tests.
  virtual Eigen::MatrixXd parameter_covariance() const = 0;
  // Fault injection for tests: overwrite the internal (scaled) covariance with any matrix, e.g. a
  // non positive-definite one; the next update must repair it. Throws std::invalid_argument
  // when the size is wrong.
  virtual void inject_internal_covariance(const Eigen::MatrixXd& P) = 0;

 protected:
  // The outcome of fusing one in-contact, finite sample.
  struct Fused {
    bool fused = false;
    bool gated = false;
    bool downweighted = false;
    bool reopened = false;
    bool repaired = false;
    // What the shared monitors need of the step, so that they do not compute it again.
    double normalised = 0.0;         // innovation / sqrt(innovation variance)
    double damping_regressor = 0.0;  // x^n x-dot, with the n of the update
  };
  // Returns the state after the update plus predicted force, innovation and NIS, and says in
  // `outcome` what the update did. Implementations pass robust() and detector() to their filter
  // engine. (The estimate is returned, not filled in, so that it is built in place in the
  // caller's result: no zeroing and no copy of it per update.)
  virtual Estimate fuse(const ContactMeasurement& measurement, Fused& outcome) = 0;
  // h and b may have changed: their variances grow by (relative_sd * value)^2. Called at a new
  // contact (the first in-contact sample after samples out of contact: another power level,
  // another spot) with both, and with b's alone when the damping shift detector fires. n, a
  // material constant, and a sensor offset keep their information.
  virtual void widen(double stiffness_relative_sd, double damping_relative_sd) = 0;
  // Model force from the current state (for skipped samples).
  virtual double predicted_force(const ContactMeasurement& measurement) const;

  // The estimate after a filter step: the state now, with the step's prediction and NIS.
  template <class Step>
  Estimate report(const Step& step, double predicted_n, double innovation_n,
                  double damping_regressor, Fused& outcome) const {
    Estimate estimate = current();
    estimate.predicted_force_n = predicted_n;
    estimate.innovation_n = innovation_n;
    estimate.nis = step.nis;
    outcome = Fused{step.fused,    step.gated,      step.downweighted, step.reopened,
                    step.repaired, step.normalised, damping_regressor};
    return estimate;
  }

  // The algorithm's own state, listed once in its visit_state (state_archive.hpp): saved,
  // checked without changing anything, and restored.
  virtual void save_filter(StateSaver& out) const = 0;
  virtual void check_filter(StateLoader& in) const = 0;
  virtual void restore_filter(StateLoader& in) = 0;

  const RobustUpdate& robust() const { return robust_; }
  ChangeDetector& detector() { return detector_; }

  void warn(const std::string& message) const;

 private:
  // The three outcomes of update(), each building its estimate in place (copy elision).
  Estimate rejected_non_finite();
  Estimate saturated(const ContactMeasurement& measurement);
  Estimate skipped(const ContactMeasurement& measurement);
  Estimate fused(const ContactMeasurement& measurement);

  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a);
  // Throws StateMismatch unless the state was saved by this algorithm, config and layout.
  void check_origin(const EstimatorState& state) const;

  EstimatorConfig config_;
  WarningSink warn_;
  EstimatorCounters counters_;
  RobustUpdate robust_;
  ChangeDetector detector_;
  DampingShiftDetector damping_detector_;
  NisMonitor nis_monitor_;
  WhitenessMonitor whiteness_;
  // Samples out of contact since the last in-contact one; a gap shorter than the change
  // detector's window (a force dip at the end of a ramp, a dropout) is not a new contact.
  std::uint64_t samples_out_of_contact_ = 0;
  bool seen_contact_ = false;
};

}  // namespace grindid::estimation
