// Contact from the tared force and/or the penetration, with hysteresis and a minimum duration
// (ContactRule explains the rule). Causal: a change is reported once its condition has held
// for min_duration_s, so a bounce or a noise spike does not toggle the state.
#pragma once

#include "grindid/preprocess/preprocess_config.hpp"

namespace grindid::preprocess {

class ContactDetector {
 public:
  explicit ContactDetector(ContactRule rule);

  // force_n / penetration_m NaN: that channel is absent and does not take part.
  bool update(double time_s, double penetration_m, double force_n);
  bool in_contact() const { return state_; }
  // Time the state last changed (-inf before any change).
  double last_change_s() const { return last_change_; }

 private:
  ContactRule rule_;
  bool state_ = false;
  bool pending_ = false;  // a candidate change is being timed
  double pending_since_ = 0.0;
  double last_change_;
};

}  // namespace grindid::preprocess
