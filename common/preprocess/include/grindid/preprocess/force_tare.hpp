// Removes the offset of a drifting force sensor (a charge amplifier's leakage): `auto` fits
// offset(t) = a + s (t - t_mean) by exponentially weighted least squares over the samples out
// of contact, and extrapolates that line through the contacts, where the offset cannot be seen.
// The weights decay per out-of-contact sample, with a memory of memory_s of such samples, so a
// long contact does not make the tracker forget what it saw just before. Until 0.5 s of
// samples spread the fit, the slope is taken as 0.
#pragma once

#include <cstddef>

#include "grindid/preprocess/preprocess_config.hpp"

namespace grindid::preprocess {

class ForceTare {
 public:
  ForceTare(ForceOffset mode, double memory_s, double rate_hz);

  // The offset at time t (0 before any observation under auto).
  double offset(double time_s) const;
  // A sample known to be out of contact (auto only; ignored otherwise).
  void observe(double time_s, double force_n);
  bool tracking() const { return mode_.mode == ForceOffset::Mode::kAuto; }
  std::size_t observations() const { return observations_; }

 private:
  ForceOffset mode_;
  double forgetting_;
  double min_span_s_ = 0.5;
  // Weighted sums about the reference time t0_ (the first observation), for conditioning.
  double t0_ = 0.0;
  double sw_ = 0.0, st_ = 0.0, stt_ = 0.0, sf_ = 0.0, stf_ = 0.0;
  double first_time_ = 0.0, last_time_ = 0.0;
  std::size_t observations_ = 0;
};

}  // namespace grindid::preprocess
