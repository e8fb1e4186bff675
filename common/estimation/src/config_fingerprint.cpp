// The fingerprint of a tuning: FNV-1a (64 bit) over the algorithm name and the exact bits of
// every field. The instance id is left out: it names the estimator, it changes nothing it
// computes.
#include <cstdint>
#include <cstring>
#include <string_view>

#include "grindid/estimation/estimator.hpp"
#include "grindid/estimation/fnv1a.hpp"

namespace grindid::estimation {
namespace {

// Each field under its name, so that a renamed or reordered field cannot collide with an old one.
class FieldHash {
 public:
  explicit FieldHash(std::string_view algorithm) { hash_.add(algorithm); }
  void add(const char* name, double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    field(name, bits);
  }
  void add(const char* name, int value) { field(name, static_cast<std::uint64_t>(value)); }
  void add(const char* name, bool value) { field(name, value ? 1u : 0u); }
  std::uint64_t value() const { return hash_.value(); }

 private:
  void field(const char* name, std::uint64_t bits) {
    hash_.add(name);
    hash_.add("=");
    hash_.add(std::string_view(reinterpret_cast<const char*>(&bits), sizeof bits));
  }

  Fnv1a hash_;
};

}  // namespace

std::uint64_t config_fingerprint(const EstimatorConfig& c) {
#if defined(__x86_64__) && defined(__GLIBCXX__)
  // A tripwire: a field added to EstimatorConfig must be added below as well. 320 bytes: two
  // strings, 29 doubles, two ints and a bool (each padded to 8).
  static_assert(sizeof(EstimatorConfig) == 320,
                "EstimatorConfig changed: add the new field to config_fingerprint");
#endif
  FieldHash h(c.algorithm);
  h.add("exponent", c.exponent);
  h.add("exponent_min", c.exponent_min);
  h.add("exponent_max", c.exponent_max);
  h.add("initial_stiffness", c.initial_stiffness);
  h.add("initial_damping", c.initial_damping);
  h.add("initial_stiffness_sd", c.initial_stiffness_sd);
  h.add("initial_damping_sd", c.initial_damping_sd);
  h.add("initial_exponent_sd", c.initial_exponent_sd);
  h.add("stiffness_process_rel", c.stiffness_process_rel);
  h.add("damping_process_rel", c.damping_process_rel);
  h.add("exponent_process_sd", c.exponent_process_sd);
  h.add("force_noise_sd", c.force_noise_sd);
  h.add("alpha", c.alpha);
  h.add("beta", c.beta);
  h.add("kappa", c.kappa);
  h.add("forgetting_factor", c.forgetting_factor);
  h.add("stiffness_forgetting_factor", c.stiffness_forgetting_factor);
  h.add("exponent_forgetting_factor", c.exponent_forgetting_factor);
  h.add("max_covariance_trace", c.max_covariance_trace);
  h.add("min_penetration_m", c.min_penetration_m);
  h.add("min_force_n", c.min_force_n);
  h.add("nis_gate", c.nis_gate);
  h.add("force_saturation_n", c.force_saturation_n);
  h.add("nis_alarm_mean", c.nis_alarm_mean);
  h.add("correlation_alarm", c.correlation_alarm);
  h.add("innovation_monitor_samples", c.innovation_monitor_samples);
  h.add("huber_threshold", c.huber_threshold);
  h.add("change_detection_samples", c.change_detection_samples);
  h.add("contact_reopen_rel", c.contact_reopen_rel);
  h.add("estimate_force_offset", c.estimate_force_offset);
  h.add("initial_force_offset_sd", c.initial_force_offset_sd);
  h.add("force_offset_process_sd", c.force_offset_process_sd);
  return h.value();
}

}  // namespace grindid::estimation
