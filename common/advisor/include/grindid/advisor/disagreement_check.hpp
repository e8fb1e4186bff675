// DisagreementRule (advisor_rules.hpp): two estimators of one stream whose valid estimates of
// the same moment differ beyond their combined uncertainty and the relative floor.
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

class DisagreementCheck {
 public:
  explicit DisagreementCheck(DisagreementRule rule) : rule_(rule) {}
  void on_estimate(const EstimateInput& input, const Validity& validity,
                   std::vector<Advisory>& out);

 private:
  struct Latest {
    double stamp_s = 0.0;
    estimation::Estimate estimate;
    bool valid = false;
  };
  // One parameter of one pair: value and sd of each side.
  void compare(const EstimateInput& input, const std::string& other, const char* name,
               const char* parameter, double floor, double a, double a_sd, double b, double b_sd,
               std::vector<Advisory>& out);

  DisagreementRule rule_;
  std::map<StreamKey, std::map<std::string, Latest>> latest_;
  // (stream, estimator, other, parameter)
  std::map<std::tuple<StreamKey, std::string, std::string, std::string>, Episode> episodes_;
};

}  // namespace grindid::advisor
