// The grindid-offline configuration file (see configs/offline.yaml for every key).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "grindid/analysis/settled.hpp"
#include "grindid/config/input_mapping.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::offline {

struct OfflineConfig {
  config::InputMapping input;
  std::vector<estimation::EstimatorConfig> estimators;
  std::size_t decimation = 1;  // output.decimation: write every k-th sample's estimates
  double settled_fraction = analysis::kDefaultSettledFraction;  // analysis.settled_fraction
  double progress_interval_s = 2.0;                             // run.progress_interval_s
  bool skip_no_contact = false;  // run.skip_no_contact (as grindid-estimator --skip-no-contact)
};

// Throws config::ConfigError naming file, line and key.
OfflineConfig load_offline_config(const std::string& path);
// The same from a parsed document (its name stands in for the file in errors).
OfflineConfig parse_offline_config(const config::YamlDocument& doc);

}  // namespace grindid::offline
