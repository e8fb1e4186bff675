#include "grindid/estimation/sigma_points.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grindid::estimation {

SigmaWeights make_sigma_weights(int dimension, double alpha, double beta, double kappa,
                                const WarningSink& warn) {
  if (!std::isfinite(alpha) || alpha <= 0.0) {
    throw std::invalid_argument("alpha: must be a finite number > 0");
  }
  if (!std::isfinite(beta)) throw std::invalid_argument("beta: must be finite");
  if (!std::isfinite(kappa)) throw std::invalid_argument("kappa: must be finite");
  const double L = static_cast<double>(dimension);
  const double spread = alpha * alpha * (L + kappa);
  if (!(spread > 0.0)) {
    std::ostringstream message;
    message << "kappa: L + lambda = alpha^2 (L + kappa) = " << spread << " with L = " << dimension
            << " must be > 0 (kappa > -L)";
    throw std::invalid_argument(message.str());
  }
  if (spread < kSmallSigmaSpread && warn) {
    std::ostringstream message;
    message << "sigma points: L + lambda = alpha^2 (L + kappa) = " << spread
            << " (alpha = " << alpha << ", kappa = " << kappa << ", L = " << dimension
            << ") is nearly zero; weights 1/(2(L+lambda)) = " << 0.5 / spread
            << " are badly conditioned (consider alpha >= 1e-3)";
    warn(message.str());
  }
  SigmaWeights w;
  w.dimension = dimension;
  w.spread = spread;
  w.sqrt_spread = std::sqrt(spread);
  w.weight = 0.5 / spread;
  const double lambda = spread - L;
  w.mean_weight0 = lambda / spread;
  w.covariance_weight0 = w.mean_weight0 + 1.0 - alpha * alpha + beta;
  w.second_order_gain = beta - alpha * alpha;
  return w;
}

}  // namespace grindid::estimation
