// How this process's participants join the plant network: the discovery profile, the
// transports, the DDS-Security identity of the service's role and the statistics topics.
//
// One setting each, from (first wins) the command line, the config's `dds:` node, the
// environment, the default:
//   --discovery / dds.discovery / GRINDID_DISCOVERY        multicast (default), server, peers
//   dds.interfaces / GRINDID_INTERFACES                    UDP interface allow-list ("a;b")
//   dds.discovery_servers / ROS_DISCOVERY_SERVER           server: "ip:port;ip:port"
//                                                          (position = server id)
//   dds.peers / GRINDID_PEERS                              peers: "ip[:port];..."
//   dds.shared_memory / GRINDID_SHARED_MEMORY              false (default: UDP, see README
//                                                          "QoS") or true
//   --security / dds.security / GRINDID_SECURITY           folder made by deploy/security/setup.sh
//   --statistics / dds.statistics / GRINDID_STATISTICS     Fast DDS statistics topics on
// ROS_DISCOVERY_SERVER alone (multicast profile) keeps Fast DDS's own behaviour: the participant
// becomes a client of those servers.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <optional>
#include <string>
#include <vector>

namespace grindid::app {
struct DeploymentOptions;
}  // namespace grindid::app

namespace grindid::dds {

namespace fdds = eprosima::fastdds::dds;

enum class DiscoveryMode { multicast, server, peers };

struct DeploymentSettings {
  std::optional<DiscoveryMode> discovery;
  std::optional<std::string> interfaces;         // "a;b"
  std::optional<std::string> discovery_servers;  // "ip:port;ip:port"
  std::optional<std::string> peers;              // "ip[:port];..."
  std::optional<bool> shared_memory;
  std::optional<std::string> security_dir;
  std::optional<bool> statistics;
};

// "multicast", "server", "peers"; std::nullopt for anything else.
std::optional<DiscoveryMode> parse_discovery_mode(const std::string& text);
const char* discovery_mode_name(DiscoveryMode mode);

// The files of one role's DDS-Security identity.
struct SecurityIdentity {
  std::string role;
  std::string dir;  // the role's folder
  std::string ca, certificate, private_key, governance, permissions;
};

// The role's identity in dir: dir itself when it holds cert.pem (one role's folder, as copied
// to a machine), else dir/<role>. DdsError naming the missing file otherwise.
SecurityIdentity find_security_identity(const std::string& dir, const std::string& role);

// Every setting resolved: command line over config over environment over default.
struct Deployment {
  std::string role;  // acquisition, estimator, logger, monitor, ...
  DiscoveryMode discovery = DiscoveryMode::multicast;
  std::vector<std::string> interfaces;
  std::string discovery_servers;
  std::vector<std::string> peers;
  // Off by default: with Fast DDS 2.9's SHM transport a reader restarted after a SIGKILL can
  // receive nothing (README "QoS"); UDP loopback loses nothing across restarts.
  bool shared_memory = false;
  std::optional<SecurityIdentity> security;
  bool statistics = false;
};

// Resolves and checks (DdsError naming the setting and its origin). getenv is injectable for
// tests; nullptr means the process environment.
Deployment resolve_deployment(const std::string& role, const app::DeploymentOptions& cli,
                              const DeploymentSettings& config,
                              const char* (*getenv_fn)(const char*) = nullptr);

// Resolves, logs and keeps the deployment for every participant this process creates next.
void use_deployment(const std::string& role, const app::DeploymentOptions& cli,
                    const DeploymentSettings& config);
const Deployment& current_deployment();

// Applies a deployment to participant QoS read from the XML profile: transports, discovery,
// security properties, statistics. DdsError when the profile cannot take it.
void apply_deployment(const Deployment& deployment, fdds::DomainParticipantQos& qos);

}  // namespace grindid::dds
