// Whether one estimator's estimate is a model a force controller may use (advisor_rules.hpp
// ValidityRule): in contact, settle_s into the contact, h and b certain enough. Keeps the
// contact onset of one estimator on one stream.
#pragma once

#include "grindid/advisor/advisor_inputs.hpp"
#include "grindid/advisor/advisor_rules.hpp"

namespace grindid::advisor {

struct Validity {
  bool valid = false;
  bool in_contact = false;
  bool onset = false;          // this estimate begins a contact
  double since_onset_s = 0.0;  // sample time since the contact began (0 out of contact)
  const char* reason = "";     // why not valid: out_of_contact, settling, uncertain
};

class ModelValidity {
 public:
  explicit ModelValidity(ValidityRule rule) : rule_(rule) {}

  Validity assess(const EstimateInput& input);

 private:
  ValidityRule rule_;
  bool in_contact_ = false;
  double onset_s_ = 0.0;
};

}  // namespace grindid::advisor
