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
    const double a = 1.0 / std::min(seen_, kMemory);
    innovation_ms_ += a * (innovation_n * innovation_n - innovation_ms_);
    regressor_ms_ += a * (regressor * regressor - regressor_ms_);
    if (seen_ < kWarmUp || !(innovation_ms_ > 0.0) || !(regressor_ms_ > 0.0)) return false;
    const double nu = std::clamp(innovation_n / std::sqrt(innovation_ms_), -kClip, kClip);
    const double u = nu * regressor / std::sqrt(regressor_ms_);
    up_.add(u - kDrift, innovation_n, regressor);
    down_.add(-u - kDrift, innovation_n, regressor);
    const Side* fired = up_.g > kThreshold ? &up_ : (down_.g > kThreshold ? &down_ : nullptr);
    if (fired == nullptr) return false;
    shift_ = fired->dd > 0.0 ? fired->fd / fired->dd : 0.0;
    restart();
    return true;
  }

  double shift() const { return shift_; }
  // A new contact, or a reopening by the level detector: the statistics start again (the rms
  // are kept: the noise and the vibration are properties of the cell).
  void restart() {
    up_ = Side{};
    down_ = Side{};
  }

  // What it has seen (state_archive.hpp); whether it is enabled comes from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("seen", self.seen_);
    a("innovation_ms", self.innovation_ms_);
    a("regressor_ms", self.regressor_ms_);
    a.part("up", self.up_);
    a.part("down", self.down_);
    a("shift", self.shift_);
  }

 private:
  struct Side {
    double g = 0.0;
    double fd = 0.0;  // sum of innovation * d since g left 0
    double dd = 0.0;  // sum of d^2
    void add(double increment, double innovation, double d) {
      g += increment;
      if (g <= 0.0) {
        *this = Side{};
        return;
      }
      fd += innovation * d;
      dd += d * d;
    }
    template <class Self, class Archive>
    static void visit_state(Self& self, Archive& a) {
      a("g", self.g);
      a("fd", self.fd);
      a("dd", self.dd);
    }
  };

  bool enabled_;
  double seen_ = 0.0;
  double innovation_ms_ = 0.0;
  double regressor_ms_ = 0.0;
  Side up_;
  Side down_;
  double shift_ = 0.0;
};

}  // namespace grindid::estimation
