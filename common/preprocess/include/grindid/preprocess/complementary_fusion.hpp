// Motion from a slow displacement gauge (low band) and an accelerometer (high band) through an
// exactly complementary pair of linear-phase FIR filters.
//
//   K = Blackman low-pass at the crossover (transition 0.5x .. 1.5x the crossover)
//   A = 1 - K                 (high-pass with a double zero at DC)
//   H = A * A                 (high band: a zero of order 4 at DC)
//   L = 1 - H = 2K - K*K      (low band)
// L + H = 1 at every frequency by construction (to rounding), and both are symmetric, so the
// fused x has no phase of its own. The high band acts on the acceleration through the double
// (x) or single (x-dot) integral. H/omega^2 is an FIR: A = D2 * Q exactly, with D2 the second
// difference [1 -2 1] (A is symmetric with zero sum), so
//   x_high  = T^2 * A * Q * Ex,  Ex ~ D2(w) / (-w^2) = (sin(w/2) / (w/2))^2
//   xd_high = T   * A * Q * Ev,  Ev ~ D2(w) / (j w)
// where only the short correction kernels Ex (even) and Ev (odd) are approximations, fitted by
// least squares up to 0.4 of the sample rate. Their gain error is what the integration costs
// (well below 0.01 % at 17-60 Hz at 512 Hz; a plain trapezoid loses 3.6 % at 53.75 Hz).
// A constant acceleration bias (gravity on a DC-coupled sensor) has no effect: H/w^2 -> 0.
// The low band's x-dot is L * (7-point central difference) on the gauge.
#pragma once

#include <cstddef>

#include "grindid/preprocess/fir_design.hpp"

namespace grindid::preprocess {

struct ComplementaryFusion {
  // All centred kernels, to be applied at the sample rate they were designed for.
  Kernel low;            // L, on the displacement -> x
  Kernel low_rate;       // L * D7 / T, on the displacement -> x-dot
  Kernel high;           // H / (-w^2), on the acceleration -> x
  Kernel high_rate;      // H / (j w), on the acceleration -> x-dot
  Kernel high_identity;  // H itself (for tests: L + H = 1)
  std::size_t half_width = 0;
};

// Throws std::invalid_argument unless 0 < crossover_hz < 0.1 * rate_hz.
ComplementaryFusion design_complementary_fusion(double rate_hz, double crossover_hz);

}  // namespace grindid::preprocess
