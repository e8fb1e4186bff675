// DriftRule (advisor_rules.hpp): h or b of one estimator moving away from the value it settled
// at for the same power. References are per estimator, source and power: a later contact at the
// same power compares with the first (wheel wear shows across passes).
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "grindid/advisor/advisor_inputs.hpp"
#include "grindid/advisor/advisor_rules.hpp"
#include "grindid/advisor/advisory.hpp"
#include "grindid/advisor/episode.hpp"
#include "grindid/advisor/model_validity.hpp"

namespace grindid::advisor {

class DriftCheck {
 public:
  explicit DriftCheck(DriftRule rule) : rule_(rule) {}
  // power_w: the stream's power set point at this sample.
  void on_estimate(const EstimateInput& input, const Validity& validity, double power_w,
                   std::vector<Advisory>& out);

 private:
  // One parameter's reference and episode.
  struct Track {
    double reference = 0.0;
    double reference_sd = 0.0;
    Episode beyond;  // beyond the band; re-armed back within half of it
  };
  struct References {
    Track stiffness;
    Track damping;
  };
  void check(Track& track, const char* name, const char* code, double band, double value, double sd,
             const EstimateInput& input, std::vector<Advisory>& out) const;

  DriftRule rule_;
  std::map<std::tuple<std::string, std::string, double>, References> references_;
};

}  // namespace grindid::advisor
