// Settings of grindid-logger (configs/logger.yaml); command-line options override them.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "grindid/dds/settings.hpp"
#include "grindid/store/record_writer.hpp"

namespace grindid::config {
class YamlDocument;
}

namespace grindid::logger {

struct LoggerConfig {
  dds::DdsSettings dds = dds::default_dds_settings();  // dds: (qos_file relative to the file)
  std::string db_path =
      "grindid.db";  // a store URI (store_uri.hpp); a file is relative to the working directory
  store::WriterOptions writer;
  std::chrono::milliseconds progress_interval{2000};
  // At stop, keep taking until every reader was quiet this long (samples still in flight) ...
  std::chrono::milliseconds drain_quiet{200};
  // ... but never longer than this (a source that is still streaming).
  std::chrono::milliseconds drain_timeout{1000};
  // At stop with the store failing (disk full): keep retrying the retained rows this long before
  // counting them as dropped.
  std::chrono::milliseconds final_commit_timeout{5000};
  std::string origin = "(defaults)";  // the config file, recorded in the run row
};

// Throws config::ConfigError ("FILE:LINE: key: message") for unknown keys and bad values.
LoggerConfig parse_logger_config(const config::YamlDocument& document);
// An empty path gives the defaults.
LoggerConfig load_logger_config(const std::string& path);

// One line for the run row and the start-up log.
std::string describe(const LoggerConfig& config);

}  // namespace grindid::logger
