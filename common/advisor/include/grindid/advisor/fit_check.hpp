// FitRule (advisor_rules.hpp): an estimator's force prediction no longer fits: its innovation
// RMSE over a window rises to `factor` times the best window of the same contact.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "grindid/advisor/advisor_inputs.hpp"
#include "grindid/advisor/advisor_rules.hpp"
#include "grindid/advisor/advisory.hpp"
#include "grindid/advisor/innovation_window.hpp"
#include "grindid/advisor/model_validity.hpp"

namespace grindid::advisor {

class FitCheck {
 public:
  explicit FitCheck(FitRule rule) : rule_(rule) {}
  void on_estimate(const EstimateInput& input, const Validity& validity,
                   std::vector<Advisory>& out);

 private:
  struct Track {
    explicit Track(double window_s) : window(window_s) {}
    InnovationWindow window;
    double best = 0.0;  // the best window of this contact (0: none yet)
    bool warned = false;
  };

  FitRule rule_;
  std::map<std::pair<std::string, StreamKey>, Track> tracks_;
};

}  // namespace grindid::advisor
