// PowerRule (advisor_rules.hpp): warns once per power level of a stream whose in-contact
// samples run above the limit.
#pragma once

#include <map>
#include <vector>

#include "grindid/advisor/advisor_inputs.hpp"
#include "grindid/advisor/advisor_rules.hpp"
#include "grindid/advisor/advisory.hpp"

namespace grindid::advisor {

class PowerCheck {
 public:
  explicit PowerCheck(PowerRule rule) : rule_(rule) {}
  void on_sample(const SampleInput& sample, std::vector<Advisory>& out);

 private:
  PowerRule rule_;
  std::map<StreamKey, double> warned_power_;  // the level last warned about, per stream
};

}  // namespace grindid::advisor
