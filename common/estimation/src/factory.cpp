#include <stdexcept>
#include <string>

#include "estimators.hpp"

namespace grindid::estimation {

const std::vector<std::string>& known_algorithms() {
  static const std::vector<std::string> names = {"ukf", "ukf-n", "rls", "rls-log"};
  return names;
}

std::unique_ptr<Estimator> make_estimator(const EstimatorConfig& config, const WarningSink& warn) {
  if (config.algorithm == "ukf") return detail::make_ukf(config, warn);
  if (config.algorithm == "ukf-n") return detail::make_ukf_exponent(config, warn);
  if (config.algorithm == "rls") return detail::make_rls(config, warn);
  if (config.algorithm == "rls-log") return detail::make_log_rls(config, warn);
  std::string list;
  for (const auto& name : known_algorithms()) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument("algorithm: unknown algorithm '" + config.algorithm + "' (expected " +
                              list + ")");
}

}  // namespace grindid::estimation
