#include "grindid/preprocess/force_tare.hpp"

#include <cmath>

namespace grindid::preprocess {

ForceTare::ForceTare(ForceOffset mode, double memory_s, double rate_hz)
    : mode_(mode), forgetting_(std::exp(-1.0 / (memory_s * rate_hz))) {}

void ForceTare::observe(double t, double f) {
  if (mode_.mode != ForceOffset::Mode::kAuto) return;
  if (observations_ == 0) {
    t0_ = t;
    first_time_ = t;
  }
  const double u = t - t0_;
  sw_ = forgetting_ * sw_ + 1.0;
  st_ = forgetting_ * st_ + u;
  stt_ = forgetting_ * stt_ + u * u;
  sf_ = forgetting_ * sf_ + f;
  stf_ = forgetting_ * stf_ + u * f;
  last_time_ = t;
  ++observations_;
}

double ForceTare::offset(double t) const {
  switch (mode_.mode) {
    case ForceOffset::Mode::kNone:
      return 0.0;
    case ForceOffset::Mode::kFixed:
      return mode_.fixed_n;
    case ForceOffset::Mode::kAuto:
      break;
  }
  if (observations_ == 0) return 0.0;
  const double mean_u = st_ / sw_;
  const double mean_f = sf_ / sw_;
  const double var_u = stt_ / sw_ - mean_u * mean_u;
  if (last_time_ - first_time_ < min_span_s_ || !(var_u > 1e-12)) return mean_f;
  const double slope = (stf_ / sw_ - mean_u * mean_f) / var_u;
  return mean_f + slope * (t - t0_ - mean_u);
}

}  // namespace grindid::preprocess
