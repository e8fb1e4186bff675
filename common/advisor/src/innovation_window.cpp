#include "grindid/advisor/innovation_window.hpp"

#include <cmath>

namespace grindid::advisor {

std::optional<double> InnovationWindow::add(const EstimateInput& input) {
  const auto& e = input.estimate;
  // Fused or rejected by the gate: a gated innovation is the clearest sign of a misfit.
  if (!(e.flags & (estimation::kUpdated | estimation::kRejectedGate)) ||
      !std::isfinite(e.innovation_n)) {
    return std::nullopt;
  }
  if (count_ == 0) start_s_ = input.stamp_s;
  sum_sq_ += e.innovation_n * e.innovation_n;
  ++count_;
  if (input.stamp_s - start_s_ < window_s_) return std::nullopt;
  last_ = std::sqrt(sum_sq_ / count_);
  sum_sq_ = 0.0;
  count_ = 0;
  return last_;
}

void InnovationWindow::restart() {
  sum_sq_ = 0.0;
  count_ = 0;
  last_.reset();
}

}  // namespace grindid::advisor
