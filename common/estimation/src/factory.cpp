// The registry of estimators by name. Adding an algorithm is its source file, which defines its
// `Algorithm` (name, whether it estimates n, its own checks, its constructor), plus its line in
// the registration list below. Whether an algorithm estimates n is recorded in its `Algorithm`
// and read through estimates_exponent() everywhere else.
#include <stdexcept>
#include <string>

#include "estimators.hpp"

namespace grindid::estimation {
namespace detail {

// Registration, one line per algorithm, in documentation order.
extern const Algorithm kUkfAlgorithm, kUkfExponentAlgorithm, kRlsAlgorithm, kLogRlsAlgorithm;
const Algorithm* const kRegistry[] = {&kUkfAlgorithm, &kUkfExponentAlgorithm, &kRlsAlgorithm,
                                      &kLogRlsAlgorithm};

}  // namespace detail
namespace {

const detail::Algorithm* find(const std::string& name) {
  for (const detail::Algorithm* entry : detail::kRegistry) {
    if (name == entry->name) return entry;
  }
  return nullptr;
}

}  // namespace

const std::vector<std::string>& known_algorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const detail::Algorithm* entry : detail::kRegistry) out.emplace_back(entry->name);
    return out;
  }();
  return names;
}

bool estimates_exponent(const std::string& algorithm) {
  const detail::Algorithm* entry = find(algorithm);
  return entry != nullptr && entry->estimates_exponent;
}

std::unique_ptr<Estimator> make_estimator(const EstimatorConfig& config, const WarningSink& warn) {
  const detail::Algorithm* entry = find(config.algorithm);
  if (entry == nullptr) {
    std::string list;
    for (const auto& name : known_algorithms()) list += (list.empty() ? "" : ", ") + name;
    throw std::invalid_argument("algorithm: unknown algorithm '" + config.algorithm +
                                "' (expected " + list + ")");
  }
  detail::validate_shared_config(config, *entry);
  if (entry->validate != nullptr) entry->validate(config);
  return entry->make(config, warn);
}

}  // namespace grindid::estimation
