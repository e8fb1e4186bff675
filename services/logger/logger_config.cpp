#include "logger_config.hpp"

#include <sstream>

#include "grindid/config/duration.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"

namespace grindid::logger {
LoggerConfig parse_logger_config(const config::YamlDocument& document) {
  LoggerConfig config;
  config.origin = document.file();
  const config::MappingReader root(document, document.root(), "");
  config.dds = dds::parse_dds_settings_of(root, document.file());
  if (root.has("logger")) {
    const auto logger = root.child("logger");
    config.db_path = logger.optional<std::string>("db", config.db_path);
    if (config.db_path.empty()) logger.fail("db", "must not be empty");
    const auto batch_rows = logger.optional_positive<long long>(
        "batch_rows", static_cast<long long>(config.writer.batch_rows));
    config.writer.batch_rows = static_cast<std::size_t>(batch_rows);
    config.writer.batch_interval =
        config::optional_duration(logger, "batch_interval_ms", config.writer.batch_interval);
    const auto max_backlog_rows = logger.optional_positive<long long>(
        "max_backlog_rows", static_cast<long long>(config.writer.max_backlog_rows));
    config.writer.max_backlog_rows = static_cast<std::size_t>(max_backlog_rows);
    config.writer.retry_max =
        config::optional_duration(logger, "retry_max_ms", config.writer.retry_max);
    config.final_commit_timeout =
        config::optional_duration(logger, "final_commit_timeout_ms", config.final_commit_timeout);
    config.progress_interval =
        config::optional_duration(logger, "progress_interval_s", config.progress_interval);
    config.drain_quiet = config::optional_duration(logger, "drain_quiet_ms", config.drain_quiet);
    config.drain_timeout =
        config::optional_duration(logger, "drain_timeout_ms", config.drain_timeout);
    logger.reject_unknown_keys();
  }
  root.reject_unknown_keys();
  return config;
}

LoggerConfig load_logger_config(const std::string& path) {
  if (path.empty()) return LoggerConfig{};
  return parse_logger_config(config::YamlDocument::load(path));
}

std::string describe(const LoggerConfig& config) {
  std::ostringstream text;
  text << config.origin << ": db=" << config.db_path << " batch_rows=" << config.writer.batch_rows
       << " batch_interval_ms=" << config.writer.batch_interval.count()
       << " max_backlog_rows=" << config.writer.max_backlog_rows
       << " qos_file=" << (config.dds.qos_file.empty() ? "(default)" : config.dds.qos_file);
  return text.str();
}

}  // namespace grindid::logger
