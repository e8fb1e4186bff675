// The RMSE of an estimator's force innovations over consecutive windows of sample time: how
// well its model predicts the measured force. In-contact estimates that were fused or rejected
// by the gate count (a model that no longer fits has its innovations gated).
#pragma once

#include <optional>

#include "grindid/advisor/advisor_inputs.hpp"

namespace grindid::advisor {

class InnovationWindow {
 public:
  explicit InnovationWindow(double window_s) : window_s_(window_s) {}

  // Adds the estimate; returns the window's RMSE (N) when this estimate completes one.
  std::optional<double> add(const EstimateInput& input);
  // The last completed window's RMSE, if any.
  std::optional<double> last() const { return last_; }
  // Forgets the window in progress and the last one (a new contact).
  void restart();

 private:
  double window_s_;
  double start_s_ = 0.0;
  double sum_sq_ = 0.0;
  long count_ = 0;
  std::optional<double> last_;
};

}  // namespace grindid::advisor
