// Both sides of a two-sided CUSUM test on a statistic x, shared by the change detectors:
//   g+ = max(0, g+ + x - drift),   g- = max(0, g- - x - drift),
// each side with the two sums, since its g last left 0, of which the least-squares (GLR)
// estimate of the shift is the ratio: sum(innovation) / count for a step of the mean
// (change_detector.hpp), sum(innovation d) / sum(d^2) for a step of a regressor's coefficient
// (damping_shift_detector.hpp).
//
// Branch-free, the two sides as the two lanes of one vector: on white innovations g returns to
// 0 at random, so a branch on it is mispredicted about every other sample, and every update
// runs two of these tests. GCC compiled std::max(g + increment, 0.0) per side to a conditional
// jump (and a product with the 0/1 of the sign test alike): those four mispredicted jumps were
// ~12 ns of rls's ~48 ns update. Here a lane whose g would go negative is cleared by a mask
// (+0, where the max gave +0 for g and a product by 0 gave -0 for the sums: the same values
// otherwise, for every finite increment).
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace grindid::estimation {

class TwoSidedCusum {
 public:
  // Feeds one sample: the statistic, the drift, and the terms of the two sums.
  void add(double x, double drift, double numerator_term, double denominator_term) {
    const Lanes next = load(g_) + (Lanes{x, -x} - drift);
    const Mask keep = next > 0.0;
    store(g_, masked(next, keep));
    store(numerator_, masked(load(numerator_) + numerator_term, keep));
    store(denominator_, masked(load(denominator_) + denominator_term, keep));
  }

  // The side whose g exceeds `threshold` (kUp first), or kNone.
  enum Side { kUp = 0, kDown = 1, kNone = -1 };
  Side beyond(double threshold) const {
    if (!(g_[0] > threshold || g_[1] > threshold)) return kNone;
    return g_[0] > threshold ? kUp : kDown;
  }
  // The shift that side has seen since its g left 0 (0 when nothing was summed).
  double shift(Side side) const {
    return denominator_[side] > 0.0 ? numerator_[side] / denominator_[side] : 0.0;
  }
  double up() const { return g_[kUp]; }
  double down() const { return g_[kDown]; }
  void reset() { *this = TwoSidedCusum{}; }

  // What it has seen (state_archive.hpp), as "up.g", "up.numerator", ..., "down.denominator".
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    auto up = SideView<Self>{self.g_[kUp], self.numerator_[kUp], self.denominator_[kUp]};
    auto down = SideView<Self>{self.g_[kDown], self.numerator_[kDown], self.denominator_[kDown]};
    a.part("up", up);
    a.part("down", down);
  }

 private:
  using Lanes = double __attribute__((vector_size(16)));
  using Mask = std::int64_t __attribute__((vector_size(16)));

  // One side's fields, const when the CUSUM is (saving, checking).
  template <class Self>
  struct SideView {
    using Field = std::conditional_t<std::is_const_v<Self>, const double, double>;
    Field& g;
    Field& numerator;
    Field& denominator;
    template <class View, class Archive>
    static void visit_state(View& self, Archive& a) {
      a("g", self.g);
      a("numerator", self.numerator);
      a("denominator", self.denominator);
    }
  };

  static Lanes load(const double (&v)[2]) {
    Lanes out;
    std::memcpy(&out, v, sizeof out);
    return out;
  }
  static void store(double (&v)[2], Lanes lanes) { std::memcpy(v, &lanes, sizeof lanes); }
  static Lanes masked(Lanes value, Mask keep) {
    return reinterpret_cast<Lanes>(reinterpret_cast<Mask>(value) & keep);
  }

  double g_[2] = {0.0, 0.0};
  double numerator_[2] = {0.0, 0.0};
  double denominator_[2] = {0.0, 0.0};
};

}  // namespace grindid::estimation
