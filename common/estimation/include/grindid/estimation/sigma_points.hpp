// Merwe scaled sigma points (paper eqs. 5-10) for an augmented dimension L:
//   lambda = alpha^2 (L + kappa) - L,   c = L + lambda = alpha^2 (L + kappa)
//   W0m = lambda / c,   W0c = W0m + 1 - alpha^2 + beta,   Wi = 1 / (2c)
// With the default alpha = 1e-3, c ~ 5e-6 and the weights are ~1e5 with W0m ~ -2e5, so the
// textbook sums lose about five digits to cancellation. The filter therefore works with
// deviations d_i = chi_i - chi_0 only; the identities
//   sum Wm (y - ybar)^2 = sum_{i>=1} Wi d_i^2 - m^2,   m = sum_{i>=1} Wi d_i  (= ybar - y0)
// give mean and covariance without ever forming W0m:
//   P = sum_{i>=1} Wi d_i d_i^T + (beta - alpha^2) m m^T.
#pragma once

#include <string>

#include "grindid/estimation/estimator.hpp"

namespace grindid::estimation {

struct SigmaWeights {
  int dimension = 0;          // L
  double spread = 0.0;        // c = L + lambda; sigma points sit at +-sqrt(c) * columns of sqrt(P)
  double sqrt_spread = 0.0;   // sqrt(c)
  double weight = 0.0;        // Wi = 1 / (2c), i >= 1
  double mean_weight0 = 0.0;  // W0m (reported only; the sums do not use it)
  double covariance_weight0 = 0.0;  // W0c (reported only)
  double second_order_gain = 0.0;   // beta - alpha^2, the weight of m m^T in the covariance
};

// Below this c the weights exceed 5e6; warned about because a model evaluated in absolute terms
// (not as a deviation) would keep only a few significant digits.
inline constexpr double kSmallSigmaSpread = 1.0e-7;

// Throws std::invalid_argument naming alpha / beta / kappa when c <= 0 or a value is not finite;
// calls warn when c < kSmallSigmaSpread.
SigmaWeights make_sigma_weights(int dimension, double alpha, double beta, double kappa,
                                const WarningSink& warn);

}  // namespace grindid::estimation
