#include "grindid/app/cli.hpp"

#include "grindid/app/domain_id.hpp"

namespace grindid::app {

void add_common_options(CLI::App& app, CommonOptions& options, bool with_domain) {
  app.add_option("--config", options.config_file, "YAML configuration file")
      ->check(CLI::ExistingFile);
  app.add_option("--log-level", options.log_level,
                 "trace, debug, info, warn, error, critical or off")
      ->capture_default_str();
  if (with_domain) {
    app.add_option("--domain", options.domain_id, "DDS domain id (overrides the config)")
        ->check([](const std::string& text) -> std::string {
          try {
            return domain_id_problem(std::stoll(text)).value_or("");
          } catch (const std::exception&) {
            return "not an integer: " + text;
          }
        });
  }
}

void add_deployment_options(CLI::App& app, DeploymentOptions& options) {
  app.add_option("--security", options.security_dir,
                 "DDS-Security folder made by deploy/security/setup.sh (or one role's folder); "
                 "the process runs with its role's identity and permissions "
                 "(default: the config's dds.security, then GRINDID_SECURITY)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--discovery", options.discovery,
                 "multicast, server (Fast DDS Discovery Server, see dds.discovery_servers / "
                 "ROS_DISCOVERY_SERVER) or peers (unicast, see dds.peers) "
                 "(default: the config's dds.discovery, then GRINDID_DISCOVERY, then multicast)")
      ->check(CLI::IsMember({"multicast", "server", "peers"}));
  app.add_flag("--statistics", options.statistics,
               "publish the Fast DDS statistics topics (for eProsima Fast DDS Monitor)");
}

int resolve_domain(const CommonOptions& options, std::optional<int> from_config, int fallback) {
  if (options.domain_id) return *options.domain_id;
  if (from_config) return *from_config;
  return fallback;
}

}  // namespace grindid::app
