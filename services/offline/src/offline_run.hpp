// Runs every configured estimator side by side over one contact CSV.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "grindid/analysis/settled_table.hpp"
#include "offline_config.hpp"

namespace grindid::offline {

struct RunRequest {
  std::string input_path;
  std::string output_path;  // empty: no estimate CSV
};

struct RunResult {
  std::size_t rows_read = 0;
  std::size_t rows_skipped = 0;
  std::size_t rows_written = 0;
  bool interrupted = false;
  analysis::SettledTable table;  // settled estimate per estimator per contact segment (+ truth)
};

// Feeds every accepted row to every estimator (rows are answered even outside contact; the
// estimators gate themselves, as grindid-estimator does), writes every decimation-th row's
// estimates, and tracks the settled estimates. stop_requested is polled to end early.
RunResult run_offline(const OfflineConfig& config, const RunRequest& request,
                      const std::function<bool()>& stop_requested = {});

}  // namespace grindid::offline
