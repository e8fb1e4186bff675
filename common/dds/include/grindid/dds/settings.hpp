// The `dds:` node every DDS service's YAML config may carry:
//   dds:
//     domain: 0                          # --domain overrides
//     qos_file: qos.xml                  # relative to the config file; --qos overrides
//     participant_profile: grindid_participant
#pragma once

#include <optional>
#include <string>

namespace grindid::config {
class MappingReader;
}  // namespace grindid::config

namespace grindid::dds {

struct DdsSettings {
  std::optional<int> domain;
  std::string qos_file;  // empty: see resolve_qos_file
  std::string participant_profile;
};

// Defaults when the config has no `dds:` node.
DdsSettings default_dds_settings();

// Reads the node; ConfigError (file:line: dds.key: ...) on unknown keys or a domain outside 0..232.
DdsSettings parse_dds_settings(const config::MappingReader& node);

// The `dds:` child of root when present, else the defaults.
DdsSettings parse_dds_settings_of(const config::MappingReader& root);

// A path from a config file, relative to that file's folder unless absolute (empty stays empty).
std::string resolve_config_path(const std::string& config_file, const std::string& path);

}  // namespace grindid::dds
