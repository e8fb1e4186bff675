#include "grindid/dds/settings.hpp"

#include <filesystem>

#include "grindid/app/domain_id.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/dds/checked.hpp"
#include "grindid/dds/qos_profiles.hpp"

namespace grindid::dds {

DdsSettings default_dds_settings() {
  DdsSettings settings;
  settings.participant_profile = kParticipantProfile;
  return settings;
}

DdsSettings parse_dds_settings(const config::MappingReader& node) {
  DdsSettings settings = default_dds_settings();
  if (node.has("domain")) {
    const int domain = node.required<int>("domain");
    if (const auto problem = app::domain_id_problem(domain)) node.fail("domain", *problem);
    settings.domain = domain;
  }
  settings.qos_file = node.optional<std::string>("qos_file", "");
  settings.participant_profile =
      node.optional<std::string>("participant_profile", settings.participant_profile);
  auto& deployment = settings.deployment;
  if (node.has("discovery")) {
    const auto text = node.required<std::string>("discovery");
    deployment.discovery = parse_discovery_mode(text);
    if (!deployment.discovery) {
      node.fail("discovery",
                "unknown discovery profile '" + text + "' (expected multicast, server or peers)");
    }
  }
  if (node.has("interfaces")) deployment.interfaces = node.required<std::string>("interfaces");
  if (node.has("discovery_servers"))
    deployment.discovery_servers = node.required<std::string>("discovery_servers");
  if (node.has("peers")) deployment.peers = node.required<std::string>("peers");
  if (node.has("shared_memory")) deployment.shared_memory = node.required<bool>("shared_memory");
  if (node.has("security")) {
    deployment.security_dir =
        resolve_config_path(node.file(), node.required<std::string>("security"));
  }
  if (node.has("statistics")) deployment.statistics = node.required<bool>("statistics");
  node.reject_unknown_keys();
  return settings;
}

DdsSettings parse_dds_settings_of(const config::MappingReader& root,
                                  const std::string& config_file) {
  DdsSettings settings =
      root.has("dds") ? parse_dds_settings(root.child("dds")) : default_dds_settings();
  settings.qos_file = resolve_config_path(config_file, settings.qos_file);
  return settings;
}

void use_deployment_of(const std::string& role, const app::DeploymentOptions& cli,
                       const DdsSettings& settings) {
  use_deployment(role, cli, settings.deployment);
}

std::string resolve_config_path(const std::string& config_file, const std::string& path) {
  if (path.empty() || config_file.empty()) return path;
  const std::filesystem::path given(path);
  if (given.is_absolute()) return path;
  return (std::filesystem::path(config_file).parent_path() / given).lexically_normal().string();
}

}  // namespace grindid::dds
