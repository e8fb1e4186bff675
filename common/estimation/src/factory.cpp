// The registry of estimators by name: adding an algorithm is its source file (which validates
// its own tuning in its make_ function) plus one line here. Whether an algorithm estimates n is
// recorded here and nowhere else.
#include <stdexcept>
#include <string>

#include "estimators.hpp"

namespace grindid::estimation {
namespace {

using Maker = std::unique_ptr<EstimatorBase> (*)(const EstimatorConfig&, const WarningSink&);

struct Registration {
  const char* name;
  bool estimates_exponent;
  Maker make;
};

// In documentation order.
const std::vector<Registration>& registry() {
  static const std::vector<Registration> entries = {
      {"ukf", false, detail::make_ukf},
      {"ukf-n", true, detail::make_ukf_exponent},
      {"rls", false, detail::make_rls},
      {"rls-log", true, detail::make_log_rls},
  };
  return entries;
}

const Registration* find(const std::string& algorithm) {
  for (const auto& entry : registry()) {
    if (algorithm == entry.name) return &entry;
  }
  return nullptr;
}

}  // namespace

const std::vector<std::string>& known_algorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : registry()) out.emplace_back(entry.name);
    return out;
  }();
  return names;
}

bool estimates_exponent(const std::string& algorithm) {
  const Registration* entry = find(algorithm);
  return entry != nullptr && entry->estimates_exponent;
}

std::unique_ptr<Estimator> make_estimator(const EstimatorConfig& config, const WarningSink& warn) {
  if (const Registration* entry = find(config.algorithm)) return entry->make(config, warn);
  std::string list;
  for (const auto& name : known_algorithms()) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument("algorithm: unknown algorithm '" + config.algorithm + "' (expected " +
                              list + ")");
}

}  // namespace grindid::estimation
