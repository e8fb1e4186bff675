#include "grindid/preprocess/contact_detector.hpp"

#include <cmath>
#include <limits>

namespace grindid::preprocess {

ContactDetector::ContactDetector(ContactRule rule)
    : rule_(rule), last_change_(-std::numeric_limits<double>::infinity()) {
  if (std::isnan(rule_.release_force_n)) rule_.release_force_n = rule_.min_force_n;
}

bool ContactDetector::update(double t, double x, double f) {
  const bool has_x = !std::isnan(x);
  const bool has_f = !std::isnan(f);
  bool wanted = state_;
  if (!state_) {
    wanted = (has_x || has_f) && (!has_x || x > rule_.min_penetration_m) &&
             (!has_f || f > rule_.min_force_n);
  } else {
    const bool lost = (has_x && !(x > rule_.min_penetration_m)) ||
                      (has_f && !(f >= rule_.release_force_n)) || (!has_x && !has_f);
    // Without hysteresis the off rule is the exact negation of the on rule.
    const bool strict = rule_.release_force_n == rule_.min_force_n;
    wanted = strict ? ((!has_x || x > rule_.min_penetration_m) &&
                       (!has_f || f > rule_.min_force_n) && (has_x || has_f))
                    : !lost;
  }
  if (wanted == state_) {
    pending_ = false;
    return state_;
  }
  if (!pending_) {
    pending_ = true;
    pending_since_ = t;
  }
  if (t - pending_since_ >= rule_.min_duration_s) {
    state_ = wanted;
    pending_ = false;
    last_change_ = t;
  }
  return state_;
}

}  // namespace grindid::preprocess
