#include "grindid/app/cli.hpp"

namespace grindid::app {

void add_common_options(CLI::App& app, CommonOptions& options, bool with_domain) {
  app.add_option("--config", options.config_file, "YAML configuration file")
      ->check(CLI::ExistingFile);
  app.add_option("--log-level", options.log_level,
                 "trace, debug, info, warn, error, critical or off")
      ->capture_default_str();
  if (with_domain) {
    app.add_option("--domain", options.domain_id, "DDS domain id (overrides the config)")
        ->check(CLI::Range(0, 232));
  }
}

int resolve_domain(const CommonOptions& options, std::optional<int> from_config, int fallback) {
  if (options.domain_id) return *options.domain_id;
  if (from_config) return *from_config;
  return fallback;
}

}  // namespace grindid::app
