#include "grindid/advisor/model_validity.hpp"

#include <cmath>

namespace grindid::advisor {

Validity ModelValidity::assess(const EstimateInput& input) {
  using namespace estimation;
  const auto& e = input.estimate;
  Validity v;
  v.in_contact = !(e.flags & (kSkippedNoContact | kRejectedNonFinite));
  if (!v.in_contact) {
    in_contact_ = false;
    v.reason = "out_of_contact";
    return v;
  }
  if (!in_contact_) {
    in_contact_ = true;
    onset_s_ = input.stamp_s;
    v.onset = true;
  }
  v.since_onset_s = input.stamp_s - onset_s_;
  if (v.since_onset_s < rule_.settle_s) {
    v.reason = "settling";
    return v;
  }
  const bool certain = std::isfinite(e.stiffness) && e.stiffness > 0.0 &&
                       e.stiffness_sd <= rule_.max_stiffness_rel_sd * e.stiffness &&
                       std::isfinite(e.damping) &&
                       e.damping_sd <= rule_.max_damping_rel_sd * std::abs(e.damping);
  if (!certain) {
    v.reason = "uncertain";
    return v;
  }
  v.valid = true;
  return v;
}

}  // namespace grindid::advisor
