// What an algorithm tells the registry (factory.cpp), and helpers shared by the estimators.
// Private to the library: use make_estimator.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>

#include "grindid/estimation/estimator_base.hpp"

namespace grindid::estimation::detail {

// One algorithm, defined in its own source file and listed once in the registry (factory.cpp).
// make_estimator runs the shared checks (config_validation.cpp), then `validate`, then `make`.
struct Algorithm {
  const char* name;         // the `algorithm` key, e.g. "ukf-n"
  bool estimates_exponent;  // n is a state (bounded by exponent_min/max) rather than fixed
  // The checks only this algorithm needs; throws std::invalid_argument("field: reason"). May be
  // null when the shared checks are all it needs.
  void (*validate)(const EstimatorConfig& config);
  // Builds the estimator from a validated config.
  std::unique_ptr<EstimatorBase> (*make)(const EstimatorConfig& config, const WarningSink& warn);
};

// The checks every algorithm shares: every tuning field's range, whether or not the algorithm
// uses it (a typo in an unused key is still a typo), and the exponent bounds where n is a state.
// Throws std::invalid_argument("field: reason") for the first invalid value.
void validate_shared_config(const EstimatorConfig& config, const Algorithm& algorithm);

// Implements the algorithm's part of save_state / restore_state from the one list of its fields,
// Derived::visit_state (state_archive.hpp).
template <class Derived>
class StatefulEstimator : public EstimatorBase {
 public:
  using EstimatorBase::EstimatorBase;

 protected:
  void save_filter(StateSaver& out) const final {
    Derived::visit_state(static_cast<const Derived&>(*this), out);
  }
  void check_filter(StateLoader& in) const final {
    Derived::visit_state(static_cast<const Derived&>(*this), in);
  }
  void restore_filter(StateLoader& in) final {
    Derived::visit_state(static_cast<Derived&>(*this), in);
  }
};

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
