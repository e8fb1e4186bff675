// Options every grindid executable accepts, so they read and behave alike.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace grindid::app {

// Network and security settings of the DDS executables (see grindid/dds/deployment.hpp for the
// config keys and environment variables behind each).
struct DeploymentOptions {
  std::optional<std::string> security_dir;  // --security DIR
  std::optional<std::string> discovery;     // --discovery multicast|server|peers
  bool statistics = false;                  // --statistics
};

struct CommonOptions {
  std::string config_file;         // --config
  std::optional<int> domain_id;    // --domain, overrides the config
  std::string log_level = "info";  // --log-level
  DeploymentOptions deployment;    // add_deployment_options (DDS executables only)
};

// Adds --config, --log-level and (when with_domain) --domain to app.
void add_common_options(CLI::App& app, CommonOptions& options, bool with_domain = true);

// Adds --qos FILE (Fast DDS XML profiles) for the executables that join a DDS domain.
// Target: std::string or std::optional<std::string>.
template <class Target>
void add_qos_option(CLI::App& app, Target& qos_file) {
  app.add_option("--qos", qos_file,
                 "Fast DDS XML profiles (default: the config's dds.qos_file, "
                 "FASTRTPS_DEFAULT_PROFILES_FILE, then <prefix>/etc/grindid, /etc/grindid, "
                 "<prefix>/share/grindid)")
      ->check(CLI::ExistingFile);
}

// Adds --security DIR, --discovery MODE and --statistics for the executables that join a DDS
// domain.
void add_deployment_options(CLI::App& app, DeploymentOptions& options);

// The DDS domain to use: --domain if given, else the config's value, else the default.
int resolve_domain(const CommonOptions& options, std::optional<int> from_config, int fallback = 0);

}  // namespace grindid::app
