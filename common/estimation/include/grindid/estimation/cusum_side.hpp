// One side of a CUSUM test, shared by the change detectors: the statistic g (reset to 0 when
// it would go negative) and the two sums, since g last left 0, of which the least-squares
// (GLR) estimate of the shift is the ratio: sum(innovation) / count for a step of the mean
// (change_detector.hpp), sum(innovation d) / sum(d^2) for a step of a regressor's coefficient
// (damping_shift_detector.hpp).
#pragma once

#include <cstdint>
#include <cstring>

namespace grindid::estimation {

struct CusumSide {
  double g = 0.0;
  double numerator = 0.0;
  double denominator = 0.0;

  // g = max(g + increment, 0), and the sums restart where g does. Branch-free: on white
  // innovations g returns to 0 at random, a branch on it is mispredicted about every other
  // sample, and every update runs four of these. Written as a bit mask because GCC compiles
  // std::max(g + increment, 0.0), and a product with the 0/1 of the sign test alike, to a
  // conditional jump: those four mispredicted jumps were ~12 ns of rls's ~48 ns update. The
  // same values as the max for every finite g + increment (a sum that restarts is +0, not -0).
  void add(double increment, double numerator_term, double denominator_term) {
    const double next = g + increment;
    const std::uint64_t keep = std::uint64_t{0} - static_cast<std::uint64_t>(next > 0.0);
    g = masked(next, keep);
    numerator = masked(numerator + numerator_term, keep);
    denominator = masked(denominator + denominator_term, keep);
  }

  // The shift since g left 0 (0 when nothing was summed).
  double shift() const { return denominator > 0.0 ? numerator / denominator : 0.0; }

  // value where keep is all ones, +0 where it is 0.
  static double masked(double value, std::uint64_t keep) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    bits &= keep;
    std::memcpy(&value, &bits, sizeof bits);
    return value;
  }

  // What it has seen (state_archive.hpp).
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("g", self.g);
    a("numerator", self.numerator);
    a("denominator", self.denominator);
  }
};

}  // namespace grindid::estimation
