// How a filter treats one innovation, shared by the UKF and RLS engines:
//  * the NIS gate: an innovation beyond `gate` (NIS) is not fused at all (a gross outlier);
//  * Huber weighting: an innovation beyond `huber` sd is fused with its variance inflated by
//    |nu| / huber, so its pull on the state is bounded (that of a `huber`-sd innovation), while
//    the Gaussian core (|nu| <= huber) is fused as usual. Huber's M-estimator loses ~5 % of the
//    efficiency at huber = 1.345 and nothing measurable at 3 on Gaussian data.
// What tells an outlier burst from a real change is the change detector (change_detector.hpp).
#pragma once

#include <cmath>

namespace grindid::estimation {

struct RobustUpdate {
  double gate = 0.0;   // NIS; <= 0 disables the gate
  double huber = 0.0;  // sd; <= 0 disables the weighting

  bool gated(double nis) const { return gate > 0.0 && !(nis <= gate); }

  // Factor (>= 1) on the innovation variance for this NIS.
  double variance_inflation(double nis) const {
    if (!(huber > 0.0) || !(nis > huber * huber)) return 1.0;
    return std::sqrt(nis) / huber;
  }
};

}  // namespace grindid::estimation
