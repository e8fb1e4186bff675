// Estimator entries of a configuration: the keys are the EstimatorConfig field names.
//   estimators:
//     - {id: ukf-1, algorithm: ukf, force_noise_sd: 0.02}
#pragma once

#include <string>
#include <vector>

#include "grindid/config/mapping_reader.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::config {

// One entry. `algorithm` is required; `id` defaults to the algorithm name; every other field
// defaults to EstimatorConfig's default. The result is validated with make_estimator, whose
// complaint is reported at the line of the field it names. Unknown keys are rejected.
estimation::EstimatorConfig parse_estimator(const MappingReader& entry);

// A non-empty sequence of entries under key, with unique ids.
std::vector<estimation::EstimatorConfig> parse_estimators(const MappingReader& parent,
                                                          const std::string& key);

// The accepted keys, in documentation order.
const std::vector<std::string>& estimator_keys();

}  // namespace grindid::config
