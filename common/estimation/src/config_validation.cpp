// The tuning checks every algorithm shares (an algorithm's own checks live in its source file).
// Messages start with the field name so the YAML layer can point at the key.
#include <cmath>
#include <stdexcept>
#include <string>

#include "estimators.hpp"

namespace grindid::estimation::detail {
namespace {

[[noreturn]] void invalid(const char* field, const std::string& message) {
  throw std::invalid_argument(std::string(field) + ": " + message);
}

void finite(const char* field, double value) {
  if (!std::isfinite(value)) invalid(field, "must be finite");
}

void positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) invalid(field, "must be a finite number > 0");
}

void non_negative(const char* field, double value) {
  if (!std::isfinite(value) || value < 0.0) invalid(field, "must be a finite number >= 0");
}

void forgetting(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0 || value > 1.0) invalid(field, "must be in (0, 1]");
}

}  // namespace

void validate_shared_config(const EstimatorConfig& c, const Algorithm& algorithm) {
  positive("exponent", c.exponent);
  positive("exponent_min", c.exponent_min);
  positive("exponent_max", c.exponent_max);
  if (!(c.exponent_min < c.exponent_max)) {
    invalid("exponent_min", "must be below exponent_max (" + std::to_string(c.exponent_max) + ")");
  }
  if (algorithm.estimates_exponent &&
      (c.exponent < c.exponent_min || c.exponent > c.exponent_max)) {
    invalid("exponent", "initial exponent must lie within [exponent_min, exponent_max]");
  }
  positive("initial_stiffness", c.initial_stiffness);
  non_negative("initial_damping", c.initial_damping);
  positive("initial_stiffness_sd", c.initial_stiffness_sd);
  positive("initial_damping_sd", c.initial_damping_sd);
  if (algorithm.estimates_exponent) {
    positive("initial_exponent_sd", c.initial_exponent_sd);
  } else {
    non_negative("initial_exponent_sd", c.initial_exponent_sd);
  }
  non_negative("stiffness_process_rel", c.stiffness_process_rel);
  non_negative("damping_process_rel", c.damping_process_rel);
  non_negative("exponent_process_sd", c.exponent_process_sd);
  positive("force_noise_sd", c.force_noise_sd);
  positive("alpha", c.alpha);
  finite("beta", c.beta);
  finite("kappa", c.kappa);
  forgetting("forgetting_factor", c.forgetting_factor);
  forgetting("stiffness_forgetting_factor", c.stiffness_forgetting_factor);
  forgetting("exponent_forgetting_factor", c.exponent_forgetting_factor);
  positive("max_covariance_trace", c.max_covariance_trace);
  non_negative("min_penetration_m", c.min_penetration_m);
  non_negative("min_force_n", c.min_force_n);
  finite("nis_gate", c.nis_gate);
  non_negative("force_saturation_n", c.force_saturation_n);
  finite("nis_alarm_mean", c.nis_alarm_mean);
  finite("correlation_alarm", c.correlation_alarm);
  if (c.innovation_monitor_samples < 0) invalid("innovation_monitor_samples", "must be >= 0");
  finite("huber_threshold", c.huber_threshold);
  non_negative("contact_reopen_rel", c.contact_reopen_rel);
  if (c.change_detection_samples < 0) invalid("change_detection_samples", "must be >= 0");
  positive("initial_force_offset_sd", c.initial_force_offset_sd);
  non_negative("force_offset_process_sd", c.force_offset_process_sd);
}

}  // namespace grindid::estimation::detail
