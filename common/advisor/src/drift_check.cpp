#include "grindid/advisor/drift_check.hpp"

#include <cmath>
#include <cstdio>

namespace grindid::advisor {

void DriftCheck::on_estimate(const EstimateInput& input, const Validity& validity, double power_w,
                             std::vector<Advisory>& out) {
  if (!rule_.enabled || !validity.valid) return;
  const auto key = std::tuple(input.estimator_id, input.stream.first, power_w);
  auto found = references_.find(key);
  const auto& e = input.estimate;
  if (found == references_.end()) {
    if (validity.since_onset_s < rule_.reference_after_s) return;
    References r;
    r.stiffness.reference = e.stiffness;
    r.stiffness.reference_sd = e.stiffness_sd;
    r.damping.reference = e.damping;
    r.damping.reference_sd = e.damping_sd;
    references_.emplace(key, r);
    return;
  }
  check(found->second.stiffness, "stiffness h", "stiffness_drift", rule_.stiffness_band,
        e.stiffness, e.stiffness_sd, input, out);
  check(found->second.damping, "damping b", "damping_drift", rule_.damping_band, e.damping,
        e.damping_sd, input, out);
}

void DriftCheck::check(Track& track, const char* name, const char* code, double band, double value,
                       double sd, const EstimateInput& input, std::vector<Advisory>& out) const {
  const double deviation = std::abs(value - track.reference);
  const double scale = std::abs(track.reference);
  const double combined_sd = std::hypot(sd, track.reference_sd);
  const bool beyond = deviation > band * scale && deviation > rule_.sigmas * combined_sd;
  if (deviation < 0.5 * band * scale) track.beyond.rearm();
  if (!track.beyond.update(beyond, input.stamp_s, rule_.hold_s)) return;
  char message[256];
  std::snprintf(message, sizeof message,
                "%s of %s moved %+.1f %% from its settled %.5g at this power (band %.0f %%)", name,
                input.estimator_id.c_str(), 100.0 * (value - track.reference) / scale,
                track.reference, 100.0 * band);
  Advisory a = advisory_about(input.stream.first, input.stream.second, input.stamp_s,
                              Severity::kWarning, code, message, input.estimator_id);
  a.value = value;
  a.reference = track.reference;
  a.limit = band * scale;
  out.push_back(std::move(a));
}

}  // namespace grindid::advisor
