// What every estimator shares: input screening (non-finite, no contact), the bookkeeping of
// flags and counters, the gate lock-out rescue and warnings about covariance repairs.
// Algorithms implement fuse() and the state accessors.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "grindid/estimation/estimator.hpp"

namespace grindid::estimation {

class EstimatorBase : public Estimator {
 public:
  EstimatorBase(EstimatorConfig config, WarningSink warn);

  // Screens the measurement, then calls fuse(). Non-finite input and samples outside contact
  // leave the state untouched.
  Estimate update(const ContactMeasurement& measurement) final;

  const EstimatorCounters& counters() const final { return counters_; }
  const EstimatorConfig& config() const final { return config_; }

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
    bool repaired = false;
  };
  // Fills `estimate` with the state after the update plus predicted force, innovation and NIS.
  // rescue: the gate rejected max_consecutive_rejections samples in a row; admit this one.
  virtual Fused fuse(const ContactMeasurement& measurement, bool rescue, Estimate& estimate) = 0;
  // Model force from the current state (for skipped samples).
  virtual double predicted_force(const ContactMeasurement& measurement) const;

  // The estimate after a filter step: the state now, with the step's prediction and NIS.
  template <class Step>
  Fused report(const Step& step, double predicted_n, double innovation_n,
               Estimate& estimate) const {
    estimate = current();
    estimate.predicted_force_n = predicted_n;
    estimate.innovation_n = innovation_n;
    estimate.nis = step.nis;
    return Fused{step.fused, step.gated, step.repaired};
  }

  void warn(const std::string& message) const;

 private:
  EstimatorConfig config_;
  WarningSink warn_;
  EstimatorCounters counters_;
  int consecutive_rejections_ = 0;
};

// Throws std::invalid_argument("field: reason") for the first invalid tuning value.
void validate_config(const EstimatorConfig& config);

}  // namespace grindid::estimation
