// Watches whether the innovations are as large as the filter expects. With the model right and
// force_noise_sd right, the NIS (innovation^2 / innovation variance) averages ~1 (0.6-1.1 on the
// simulated cell). A running mean well above that says the reported sd are too small: the
// force noise is larger than configured (a coarse converter step), or the data do not fit the
// model (a skew between the force and motion channels, a clipped channel, an unmodelled
// resonance). The monitor only reports; it never changes what the filter fuses.
//
// Exponentially weighted mean over ~`samples` samples, each NIS capped at kCap so that one
// gross outlier moves it by at most kCap / samples; the alarm is raised when the mean exceeds
// `alarm_mean` and cleared when it falls back below halfway between 1 and `alarm_mean`, so
// that a mean hovering at the threshold does not raise it again and again.
#pragma once

#include <algorithm>

#include "grindid/estimation/alarm_latch.hpp"

namespace grindid::estimation {

class NisMonitor {
 public:
  static constexpr double kCap = 25.0;

  // alarm_mean <= 0 or samples <= 0 disables the monitor.
  NisMonitor(double alarm_mean, int samples)
      : alarm_(samples > 0 ? alarm_mean : 0.0),
        clear_(0.5 * (1.0 + alarm_mean)),
        rate_(samples > 0 ? 1.0 / samples : 0.0) {}

  bool enabled() const { return alarm_ > 0.0; }
  bool on() const { return latch_.on(); }
  double mean() const { return mean_; }

  // Feeds the NIS of one in-contact sample; returns true when this sample raised the alarm.
  bool observe(double nis) {
    if (!enabled() || !(nis >= 0.0)) return false;
    mean_ += rate_ * (std::min(nis, kCap) - mean_);
    return latch_.update(mean_ > alarm_, mean_ < clear_);
  }

  // What it has seen (state_archive.hpp); the thresholds come from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("mean", self.mean_);
    a.part("alarm", self.latch_);
  }

 private:
  double alarm_;
  double clear_;
  double rate_;
  double mean_ = 1.0;  // the value expected with the model and noise right
  AlarmLatch latch_;
};

}  // namespace grindid::estimation
