// Every tuning field of EstimatorConfig (all but id and algorithm) under its name, which is
// also its YAML key: the one list that the config reader and the checkpoint fingerprint walk.
// A new field is added here and nowhere else. The order is part of the fingerprint (the hash
// runs over the fields in this order), so new fields go at the end.
#pragma once

#include "grindid/estimation/estimator.hpp"

namespace grindid::estimation {

// Calls visit(name, field) for each tuning field of config (EstimatorConfig or const
// EstimatorConfig); field is a double, int or bool reference.
template <class Config, class Visit>
void for_each_tuning_field(Config& config, Visit&& visit) {
  visit("exponent", config.exponent);
  visit("exponent_min", config.exponent_min);
  visit("exponent_max", config.exponent_max);
  visit("initial_stiffness", config.initial_stiffness);
  visit("initial_damping", config.initial_damping);
  visit("initial_stiffness_sd", config.initial_stiffness_sd);
  visit("initial_damping_sd", config.initial_damping_sd);
  visit("initial_exponent_sd", config.initial_exponent_sd);
  visit("stiffness_process_rel", config.stiffness_process_rel);
  visit("damping_process_rel", config.damping_process_rel);
  visit("exponent_process_sd", config.exponent_process_sd);
  visit("force_noise_sd", config.force_noise_sd);
  visit("alpha", config.alpha);
  visit("beta", config.beta);
  visit("kappa", config.kappa);
  visit("forgetting_factor", config.forgetting_factor);
  visit("stiffness_forgetting_factor", config.stiffness_forgetting_factor);
  visit("exponent_forgetting_factor", config.exponent_forgetting_factor);
  visit("max_covariance_trace", config.max_covariance_trace);
  visit("min_penetration_m", config.min_penetration_m);
  visit("min_force_n", config.min_force_n);
  visit("nis_gate", config.nis_gate);
  visit("force_saturation_n", config.force_saturation_n);
  visit("nis_alarm_mean", config.nis_alarm_mean);
  visit("correlation_alarm", config.correlation_alarm);
  visit("innovation_monitor_samples", config.innovation_monitor_samples);
  visit("huber_threshold", config.huber_threshold);
  visit("change_detection_samples", config.change_detection_samples);
  visit("contact_reopen_rel", config.contact_reopen_rel);
  visit("estimate_force_offset", config.estimate_force_offset);
  visit("initial_force_offset_sd", config.initial_force_offset_sd);
  visit("force_offset_process_sd", config.force_offset_process_sd);
}

}  // namespace grindid::estimation
