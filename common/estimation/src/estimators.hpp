// Constructors of the concrete estimators (private to the library; use make_estimator).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>

#include "grindid/estimation/estimator_base.hpp"

namespace grindid::estimation::detail {

std::unique_ptr<EstimatorBase> make_ukf(const EstimatorConfig& config, const WarningSink& warn);
std::unique_ptr<EstimatorBase> make_ukf_exponent(const EstimatorConfig& config,
                                                 const WarningSink& warn);
std::unique_ptr<EstimatorBase> make_rls(const EstimatorConfig& config, const WarningSink& warn);
std::unique_ptr<EstimatorBase> make_log_rls(const EstimatorConfig& config, const WarningSink& warn);

inline double square(double v) {
  return v * v;
}

// |s| for a relative random walk of a scaled parameter s (O(1)), floored at 1 % of the initial
// scale so that a parameter passing through 0 keeps moving.
inline double relative_scale(double scaled) {
  return std::max(std::abs(scaled), 0.01);
}

// Scale of b for the internal normalisation: b0, or its sd when the initial b is zero.
inline double damping_scale(const EstimatorConfig& c) {
  return c.initial_damping > 0.0 ? c.initial_damping : c.initial_damping_sd;
}

}  // namespace grindid::estimation::detail
