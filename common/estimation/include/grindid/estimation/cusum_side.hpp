// One side of a CUSUM test, shared by the change detectors: the statistic g (reset to 0 when
// it would go negative) and the two sums, since g last left 0, of which the least-squares
// (GLR) estimate of the shift is the ratio: sum(innovation) / count for a step of the mean
// (change_detector.hpp), sum(innovation d) / sum(d^2) for a step of a regressor's coefficient
// (damping_shift_detector.hpp).
#pragma once

#include <algorithm>

namespace grindid::estimation {

struct CusumSide {
  double g = 0.0;
  double numerator = 0.0;
  double denominator = 0.0;

  // Branch-free: on white innovations g returns to 0 at random, a branch on it would be
  // mispredicted about every other sample, and every update runs four of these.
  void add(double increment, double numerator_term, double denominator_term) {
    g = std::max(g + increment, 0.0);
    const double kept = g > 0.0 ? 1.0 : 0.0;
    numerator = (numerator + numerator_term) * kept;
    denominator = (denominator + denominator_term) * kept;
  }

  // The shift since g left 0 (0 when nothing was summed).
  double shift() const { return denominator > 0.0 ? numerator / denominator : 0.0; }

  // What it has seen (state_archive.hpp).
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("g", self.g);
    a("numerator", self.numerator);
    a("denominator", self.denominator);
  }
};

}  // namespace grindid::estimation
