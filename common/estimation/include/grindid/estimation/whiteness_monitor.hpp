// Watches whether the innovations are white, as every filter here assumes: the reported sd of
// h, b and n count each sample's noise as independent of the previous one. Coloured force noise
// (a resonance of the dynamometer, an analogue filter, mains pick-up) has a small lag-1 effect
// on the NIS but makes the noise at the low frequencies that carry h and n several times
// larger than the white assumption says, so the sd are too small there.
//
// Exponentially weighted lag-1 correlation of the normalised innovations nu = innovation /
// sqrt(S) over ~`samples` samples, nu clipped to +-kClip so that one gross outlier counts like
// a few large ones: r = mean(nu_k nu_{k-1}) / mean(nu_k^2). White innovations give |r| below
// ~0.1 (sd ~1/sqrt(samples)); AR(1) force noise of coefficient phi gives r ~ phi. The alarm
// is raised when r exceeds `alarm` and cleared below 0.7 alarm. Pairs never span a gap in the
// data: restart() forgets the previous innovation. It only reports.
#pragma once

#include <algorithm>

#include "grindid/estimation/alarm_latch.hpp"

namespace grindid::estimation {

class WhitenessMonitor {
 public:
  static constexpr double kClip = 5.0;

  // alarm <= 0 or samples <= 0 disables the monitor.
  WhitenessMonitor(double alarm, int samples)
      : alarm_(samples > 0 ? alarm : 0.0), rate_(samples > 0 ? 1.0 / samples : 0.0) {}

  bool enabled() const { return alarm_ > 0.0; }
  bool on() const { return latch_.on(); }
  double correlation() const { return lag1_ / power_; }

  // The next innovation does not follow the last one (samples out of contact between them).
  void restart() { have_previous_ = false; }

  // Feeds one normalised innovation; returns true when this sample raised the alarm.
  bool observe(double normalised) {
    if (!enabled() || !(normalised == normalised)) return false;
    const double nu = std::clamp(normalised, -kClip, kClip);
    power_ += rate_ * (nu * nu - power_);
    if (have_previous_) lag1_ += rate_ * (nu * previous_ - lag1_);
    previous_ = nu;
    have_previous_ = true;
    // r = lag1 / power against the thresholds, multiplied out (power > 0): no division.
    return latch_.update(lag1_ > alarm_ * power_, lag1_ < 0.7 * alarm_ * power_);
  }

  // What it has seen (state_archive.hpp); the thresholds come from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("power", self.power_);
    a("lag1", self.lag1_);
    a("previous", self.previous_);
    a("have_previous", self.have_previous_);
    a.part("alarm", self.latch_);
  }

 private:
  double alarm_;
  double rate_;
  double power_ = 1.0;  // the values expected of white innovations
  double lag1_ = 0.0;
  double previous_ = 0.0;
  bool have_previous_ = false;
  AlarmLatch latch_;
};

}  // namespace grindid::estimation
