// The information limit of one contact segment: the batch least-squares fit of the same
// Hunt-Crossley model F = h x^n + b x^n x-dot to all of the segment's samples, with its
// standard deviations. For a fixed n the model is linear in [h, b]; with n free, n is found by
// a golden-section search of the residual over [n_lo, n_hi] (for each n the best [h, b] is
// linear), and the 3x3 covariance comes from the Jacobian [x^n, x^n x-dot, F_model ln x] at
// the optimum with the residual variance. The sensor noise of x and x-dot is thereby counted
// as force noise, as the recursive estimators see it too.
#pragma once

#include <vector>

#include "grindid/estimation/estimator.hpp"

namespace grindid::analysis {

struct BatchFit {
  double stiffness = 0.0, damping = 0.0, exponent = 0.0;
  double stiffness_sd = 0.0, damping_sd = 0.0, exponent_sd = 0.0;  // exponent_sd 0: n fixed
  double residual_sd = 0.0;
};

// data: the segment's in-contact samples (x > 0), at least 4. estimate_exponent false: n is
// fixed_n; true: n is searched within [n_lo, n_hi].
BatchFit batch_fit(const std::vector<estimation::ContactMeasurement>& data, bool estimate_exponent,
                   double fixed_n, double n_lo = 0.8, double n_hi = 2.2);

}  // namespace grindid::analysis
