// Optional settings of grindid-summary (--config FILE):  summary: {settled_fraction: 0.05}
#pragma once

#include <string>

#include "db_summary.hpp"

namespace grindid::summary {

// An empty path gives the defaults. Throws config::ConfigError naming file, line and key.
SummaryOptions load_summary_config(const std::string& path);

}  // namespace grindid::summary
