// The `dds:` node every DDS service's YAML config may carry:
//   dds:
//     domain: 0                          # --domain overrides
//     qos_file: qos.xml                  # relative to the config file; --qos overrides
//     participant_profile: grindid_participant
//     discovery: multicast                 # or server, peers; --discovery overrides
//     interfaces: "192.168.10.5"           # UDP allow-list, ';'-separated
//     discovery_servers: "10.0.0.1:11811;10.0.0.2:11811"
//     peers: "10.0.0.2;10.0.0.3"
//     shared_memory: true                  # false between hosts
//     security: security/                  # relative to the config file; --security overrides
//     statistics: false                    # --statistics
// (grindid/dds/deployment.hpp: the environment variables and the order they are read in)
#pragma once

#include <optional>
#include <string>

#include "grindid/dds/deployment.hpp"

namespace grindid::config {
class MappingReader;
}  // namespace grindid::config

namespace grindid::dds {

struct DdsSettings {
  std::optional<int> domain;
  std::string qos_file;  // empty: see resolve_qos_file
  std::string participant_profile;
  DeploymentSettings deployment;
};

// Defaults when the config has no `dds:` node.
DdsSettings default_dds_settings();

// Reads the node; ConfigError (file:line: dds.key: ...) on unknown keys or a domain outside 0..232.
DdsSettings parse_dds_settings(const config::MappingReader& node);

// The `dds:` child of root when present, else the defaults; its qos_file resolved relative to
// config_file (the file root was read from).
DdsSettings parse_dds_settings_of(const config::MappingReader& root,
                                  const std::string& config_file);

// Resolves the settings of role (acquisition, estimator, logger, monitor) from the command line,
// this config node and the environment, and keeps them for the participants the process creates.
void use_deployment_of(const std::string& role, const app::DeploymentOptions& cli,
                       const DdsSettings& settings);

// A path from a config file, relative to that file's folder unless absolute (empty stays empty).
std::string resolve_config_path(const std::string& config_file, const std::string& path);

}  // namespace grindid::dds
