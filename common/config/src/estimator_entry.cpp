#include "grindid/config/estimator_entry.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "field_error.hpp"
#include "grindid/estimation/tuning_fields.hpp"

namespace grindid::config {
namespace {

using estimation::EstimatorConfig;

std::string algorithm_list() {
  std::string list;
  for (const auto& name : estimation::known_algorithms()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

const std::vector<std::string>& estimator_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"id", "algorithm"};
    const EstimatorConfig defaults;
    estimation::for_each_tuning_field(defaults,
                                      [&k](const char* key, const auto&) { k.emplace_back(key); });
    return k;
  }();
  return keys;
}

EstimatorConfig parse_estimator(const MappingReader& entry) {
  EstimatorConfig config;
  config.algorithm = entry.required<std::string>("algorithm");
  const auto& known = estimation::known_algorithms();
  if (std::find(known.begin(), known.end(), config.algorithm) == known.end()) {
    entry.fail("algorithm",
               "unknown algorithm '" + config.algorithm + "' (expected " + algorithm_list() + ")");
  }
  config.id = entry.optional<std::string>("id", config.algorithm);
  if (config.id.empty()) entry.fail("id", "must not be empty");
  // Each tuning field under its own key, of its own type; absent keys keep the default.
  estimation::for_each_tuning_field(config, [&entry](const char* key, auto& value) {
    value = entry.optional<std::decay_t<decltype(value)>>(key, value);
  });
  entry.reject_unknown_keys();
  try {
    estimation::make_estimator(config);
  } catch (const std::invalid_argument& error) {
    detail::fail_at_named_key(entry, error.what(), estimator_keys());
  }
  return config;
}

std::vector<EstimatorConfig> parse_estimators(const MappingReader& parent, const std::string& key) {
  const auto entries = parent.sequence(key);
  if (entries.empty()) parent.fail(key, "at least one estimator is needed");
  std::vector<EstimatorConfig> configs;
  std::set<std::string> ids;
  for (const auto& entry : entries) {
    configs.push_back(parse_estimator(entry));
    if (!ids.insert(configs.back().id).second) {
      entry.fail("id", "duplicate estimator id '" + configs.back().id + "'");
    }
  }
  return configs;
}

}  // namespace grindid::config
