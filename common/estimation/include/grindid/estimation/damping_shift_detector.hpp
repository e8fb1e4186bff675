// Tells a change of b alone (h unchanged) from noise.
//
// b is seen only through d = x^n x-dot, which averages to zero over the vibration: a step of b
// leaves the mean of the innovations at zero, so the level detector (change_detector.hpp) never
// fires, and with the long-memory default tuning the filters would take tens of seconds to
// follow it. What a step of b does change is the correlation of the innovations with d: the
// innovation becomes ~ db d + noise. This detector runs a two-sided CUSUM on
//   u = clip(innovation / rms(innovation), +-kClip) * d / rms(d),
// whose mean is 0 without a change (sd ~1) and db rms(d) / rms(innovation) after one. Both rms
// are running estimates (memory kMemory samples), so a mis-set force_noise_sd neither raises
// false alarms nor hides a change.
//   kDrift 0.12: shifts of at least ~0.25 sd of u are sought (a +45 % step of b at the simulated
//   cell's 30 N is ~0.3); the random walk follows smaller ones.
//   kThreshold 65: u = nu d is heavier-tailed than a Gaussian (d is a sum of tones), so the
//   textbook run length exp(2 k h) / (2 k^2) overstates the quiet time; measured on white
//   innovations with the cell's two-tone d: about one false alarm per hour at (0.12, 50), none
//   in 4 h at (0.12, 65). A +45 % step of b is then confirmed after ~650 samples (1.3 s).
// At an alarm the size of the step is its least-squares (GLR) estimate since the statistic last
// left 0: db = sum(innovation d) / sum(d^2), in the units of b. It runs high (the start of the
// run is where the noise happened to help; +35 % for a +45 % step), which only makes the
// reopening a little wider than needed.
#pragma once

#include <algorithm>
#include <cmath>

#include "grindid/estimation/cusum_side.hpp"

namespace grindid::estimation {

class DampingShiftDetector {
 public:
  static constexpr double kClip = 4.0;
  static constexpr double kDrift = 0.12;
  static constexpr double kThreshold = 65.0;
  static constexpr double kMemory = 512.0;  // samples of the running rms
  static constexpr double kWarmUp = 128.0;  // samples before the rms are trusted

  explicit DampingShiftDetector(bool enabled = true) : enabled_(enabled) {}

  // Feeds one fused sample: its force innovation (N) and damping regressor d = x^n x-dot.
  // Returns true at an alarm (then shift() is valid and the statistics restart).
  bool observe(double innovation_n, double regressor) {
    if (!enabled_ || !std::isfinite(innovation_n) || !std::isfinite(regressor)) return false;
    seen_ += 1.0;
    // A running mean while fewer than kMemory samples were seen, then an exponential one (no
    // division per sample once it is).
    const double a = seen_ < kMemory ? 1.0 / seen_ : 1.0 / kMemory;
    const double innovation_sq = innovation_n * innovation_n;
    const double dd = regressor * regressor;
    innovation_ms_ += a * (innovation_sq - innovation_ms_);
    regressor_ms_ += a * (dd - regressor_ms_);
    if (seen_ < kWarmUp || !(innovation_ms_ > 0.0) || !(regressor_ms_ > 0.0)) return false;
    // u = clip(innovation / rms_f) * d / rms_d; an innovation beyond the clip (rare) takes the
    // long way.
    double u = innovation_n * regressor * inverse_rms_product();
    if (innovation_sq > kClip * kClip * innovation_ms_) {
      u = std::copysign(kClip, innovation_n) * regressor / std::sqrt(regressor_ms_);
    }
    const double fd = innovation_n * regressor;
    sides_.add(u, kDrift, fd, dd);
    const TwoSidedCusum::Side fired = sides_.beyond(kThreshold);
    if (fired == TwoSidedCusum::kNone) return false;
    shift_ = sides_.shift(fired);
    restart();
    return true;
  }

  double shift() const { return shift_; }
  // A new contact, or a reopening by the level detector: the statistics start again (the rms
  // are kept: the noise and the vibration are properties of the cell).
  void restart() { sides_.reset(); }

  // What it has seen (state_archive.hpp); whether it is enabled comes from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("seen", self.seen_);
    a("innovation_ms", self.innovation_ms_);
    a("regressor_ms", self.regressor_ms_);
    a("inverse_rms_product", self.inverse_rms_product_);
    TwoSidedCusum::visit_state(self.sides_, a);
    a("shift", self.shift_);
  }

 private:
  // 1 / sqrt(innovation_ms * regressor_ms). Once the means have settled the product moves by
  // about 1 % per sample, so one Newton step from the previous value keeps it right to ~1e-5
  // (3/8 of the squared step) without the divider, which is on every update's path; after a
  // jump of more than 10 % (an outlier, the warm-up) it is computed afresh.
  double inverse_rms_product() {
    const double product = innovation_ms_ * regressor_ms_;
    const double e = product * inverse_rms_product_ * inverse_rms_product_;
    if (std::abs(e - 1.0) < 0.1) {
      inverse_rms_product_ *= 1.5 - 0.5 * e;
    } else {
      inverse_rms_product_ = 1.0 / std::sqrt(product);
    }
    return inverse_rms_product_;
  }

  bool enabled_;
  double seen_ = 0.0;
  double innovation_ms_ = 0.0;
  double regressor_ms_ = 0.0;
  double inverse_rms_product_ = 0.0;
  TwoSidedCusum sides_;
  double shift_ = 0.0;
};

}  // namespace grindid::estimation
