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
//
// The test runs on blocks of kBlock samples: per sample only the block's sums grow (four
// independent additions, no division), and at the end of a block the rms, the normalisation
// and the CUSUM move once, with the block's sum of u and kBlock times the drift. A CUSUM on
// block sums can only lie at or below the per-sample one (it clears negative excursions at block
// ends only), so it raises no more false alarms and confirms a step a little later: a +45 %
// step after 656 samples on average over 50 seeds, against 609 per sample. Per sample, the
// running normalisation's chain from one sample to the next (a Newton step on 1 / rms) cost
// ~5 ns of rls's ~30 ns update; per block it is a fraction of a nanosecond per sample.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "grindid/estimation/cusum_side.hpp"

namespace grindid::estimation {

class DampingShiftDetector {
 public:
  static constexpr double kClip = 4.0;
  static constexpr double kDrift = 0.12;
  static constexpr double kThreshold = 65.0;
  static constexpr double kMemory = 512.0;     // samples of the running rms
  static constexpr double kWarmUp = 128.0;     // samples before the rms are trusted
  static constexpr std::uint64_t kBlock = 16;  // samples per step of the test

  explicit DampingShiftDetector(bool enabled = true) : enabled_(enabled) {}

  // Feeds one fused sample: its force innovation (N) and damping regressor d = x^n x-dot.
  // Returns true at an alarm (then shift() is valid and the statistics restart).
  bool observe(double innovation_n, double regressor) {
    if (!enabled_ || !std::isfinite(innovation_n) || !std::isfinite(regressor)) return false;
    // An innovation beyond kClip rms (rare) counts as kClip rms, with its sign.
    const double clipped =
        std::abs(innovation_n) > clip_n_ ? std::copysign(clip_n_, innovation_n) : innovation_n;
    block_.innovation_sq += innovation_n * innovation_n;
    block_.regressor_sq += regressor * regressor;
    block_.product += innovation_n * regressor;
    block_.clipped_product += clipped * regressor;
    if (++block_.samples < kBlock) return false;
    return close_block();
  }

  double shift() const { return shift_; }
  // A new contact, or a reopening by the level detector: the statistics start again (the rms
  // are kept: the noise and the vibration are properties of the cell; the block in progress
  // is dropped, it straddles the change).
  void restart() {
    sides_.reset();
    block_ = Block{};
  }

  // What it has seen (state_archive.hpp); whether it is enabled comes from the config.
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("blocks", self.blocks_);
    a("innovation_ms", self.innovation_ms_);
    a("regressor_ms", self.regressor_ms_);
    a("clip_n", self.clip_n_);
    a("block.samples", self.block_.samples);
    a("block.innovation_sq", self.block_.innovation_sq);
    a("block.regressor_sq", self.block_.regressor_sq);
    a("block.product", self.block_.product);
    a("block.clipped_product", self.block_.clipped_product);
    TwoSidedCusum::visit_state(self.sides_, a);
    a("shift", self.shift_);
  }

 private:
  struct Block {
    std::uint64_t samples = 0;
    double innovation_sq = 0.0;    // sum of innovation^2
    double regressor_sq = 0.0;     // sum of d^2
    double product = 0.0;          // sum of innovation d
    double clipped_product = 0.0;  // sum of clip(innovation) d
  };

  // Out of line: once per kBlock samples.
  __attribute__((noinline)) bool close_block() {
    const Block block = block_;
    block_ = Block{};
    blocks_ += 1.0;
    // A running mean while fewer than kMemory samples were seen, then an exponential one.
    constexpr double kBlocksInMemory = kMemory / kBlock;
    const double a = blocks_ < kBlocksInMemory ? 1.0 / blocks_ : 1.0 / kBlocksInMemory;
    innovation_ms_ += a * (block.innovation_sq / kBlock - innovation_ms_);
    regressor_ms_ += a * (block.regressor_sq / kBlock - regressor_ms_);
    if (!(innovation_ms_ > 0.0) || !(regressor_ms_ > 0.0)) return false;
    clip_n_ = kClip * std::sqrt(innovation_ms_);
    if (blocks_ * kBlock < kWarmUp) return false;
    const double u = block.clipped_product / std::sqrt(innovation_ms_ * regressor_ms_);
    sides_.add(u, kDrift * kBlock, block.product, block.regressor_sq);
    const TwoSidedCusum::Side fired = sides_.beyond(kThreshold);
    if (fired == TwoSidedCusum::kNone) return false;
    shift_ = sides_.shift(fired);
    restart();
    return true;
  }

  bool enabled_;
  double blocks_ = 0.0;
  double innovation_ms_ = 0.0;
  double regressor_ms_ = 0.0;
  // kClip rms of the innovations; no clip before the rms is known (finite: checkpoints hold
  // finite values).
  double clip_n_ = std::numeric_limits<double>::max();
  Block block_;
  TwoSidedCusum sides_;
  double shift_ = 0.0;
};

}  // namespace grindid::estimation
