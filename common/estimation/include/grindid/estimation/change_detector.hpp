// Tells a persistent shift of the force innovations (the parameters moved: a new power level, a
// new contact) from a burst of outliers (an impact, a loose connector) by its duration.
//
// Two-sided CUSUM on the normalised innovation nu = innovation / sqrt(S), each sample's
// contribution clipped to +-kClip so that one huge outlier counts no more than a few ordinary
// large ones:
//   g+ = max(0, g+ + min(nu, kClip) - kDrift),   g- = max(0, g- - max(nu, -kClip) - kDrift).
// An alarm needs g > threshold = samples * (kClip - kDrift): at least `samples` consecutive
// innovations at the clip on one side, i.e. a burst shorter than `samples` never raises one,
// while a shift of the force by >= 4 sd is confirmed after exactly `samples` samples. Smaller
// shifts take longer (a 1-sd shift ~7x longer), and those the process noise follows anyway.
// With white innovations the drift keeps g near 0 (false alarms are practically never seen).
// At the alarm the detector reports the size of the shift: the mean raw innovation (N) since g
// last left 0 (the GLR estimate of a step that began then), which the filter uses to reopen its
// covariance just enough to explain it.
#pragma once

#include <algorithm>

#include "grindid/estimation/cusum_side.hpp"

namespace grindid::estimation {

class ChangeDetector {
 public:
  static constexpr double kClip = 4.0;
  static constexpr double kDrift = 0.5;

  // samples <= 0 disables the detector.
  explicit ChangeDetector(int samples = 0)
      : threshold_(samples > 0 ? samples * (kClip - kDrift) : 0.0) {}

  bool enabled() const { return threshold_ > 0.0; }

  // Feeds one innovation; returns true at an alarm (then shift() is valid and the detector is
  // reset).
  bool observe(double normalised, double innovation_n) {
    if (!enabled()) return false;
    const double nu = std::clamp(normalised, -kClip, kClip);
    sides_.add(nu, kDrift, innovation_n, 1.0);
    const TwoSidedCusum::Side fired = sides_.beyond(threshold_);
    if (fired == TwoSidedCusum::kNone) return false;
    shift_ = sides_.shift(fired);
    reset();
    return true;
  }

  double shift() const { return shift_; }
  void reset() { sides_.reset(); }
  // Largest of the two statistics, in units of the threshold (diagnostics, tests).
  double level() const {
    return enabled() ? std::max(sides_.up(), sides_.down()) / threshold_ : 0.0;
  }

  // What it has seen (state_archive.hpp); the threshold comes from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    TwoSidedCusum::visit_state(self.sides_, a);
    a("shift", self.shift_);
  }

 private:
  double threshold_;
  TwoSidedCusum sides_;
  double shift_ = 0.0;
};

}  // namespace grindid::estimation
