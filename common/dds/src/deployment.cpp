#include "grindid/dds/deployment.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <memory>
#include <mutex>
#include <sstream>

#include "grindid/app/cli.hpp"
#include "grindid/dds/error.hpp"
#include "security_properties.hpp"

namespace grindid::dds {
namespace {

namespace rtps = eprosima::fastrtps::rtps;
namespace transport = eprosima::fastdds::rtps;

// A participant's peers mode reaches at most this many participants per listed host (Fast DDS
// opens one port per participant id; its default of 4 is small for an estimation server).
constexpr std::uint32_t kPeerParticipantsPerHost = 10;

// Every Fast DDS statistics topic: what eProsima's Fast DDS Monitor shows.
const char* const kStatisticsTopics =
    "HISTORY_LATENCY_TOPIC;NETWORK_LATENCY_TOPIC;PUBLICATION_THROUGHPUT_TOPIC;"
    "SUBSCRIPTION_THROUGHPUT_TOPIC;RTPS_SENT_TOPIC;RTPS_LOST_TOPIC;HEARTBEAT_COUNT_TOPIC;"
    "ACKNACK_COUNT_TOPIC;NACKFRAG_COUNT_TOPIC;GAP_COUNT_TOPIC;DATA_COUNT_TOPIC;RESENT_DATAS_TOPIC;"
    "SAMPLE_DATAS_TOPIC;PDP_PACKETS_TOPIC;EDP_PACKETS_TOPIC;DISCOVERY_TOPIC;PHYSICAL_DATA_TOPIC";

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ';')) {
    const auto first = item.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    items.push_back(item.substr(first, item.find_last_not_of(" \t") - first + 1));
  }
  return items;
}

// One setting's value and where it came from, for error messages.
template <class T>
struct Chosen {
  std::optional<T> value;
  std::string origin;
};

template <class T>
Chosen<T> first_of(std::initializer_list<std::pair<std::optional<T>, std::string>> candidates) {
  for (const auto& [value, origin] : candidates) {
    if (value) return {value, origin};
  }
  return {};
}

std::optional<std::string> env_value(const char* (*getenv_fn)(const char*), const char* name) {
  const char* value = getenv_fn(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string(value);
}

std::optional<bool> parse_bool(const std::string& text) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return false;
  return std::nullopt;
}

const char* system_getenv(const char* name) {
  return std::getenv(name);
}

rtps::Locator_t peer_locator(const std::string& peer) {
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  std::string address = peer;
  std::uint32_t port = 0;  // 0: Fast DDS tries the ports of participant ids 0..N
  if (const auto colon = peer.rfind(':'); colon != std::string::npos) {
    address = peer.substr(0, colon);
    try {
      std::size_t used = 0;
      const unsigned long value = std::stoul(peer.substr(colon + 1), &used);
      if (used != peer.size() - colon - 1 || value == 0 || value > 65535)
        throw std::out_of_range("");
      port = static_cast<std::uint32_t>(value);
    } catch (const std::exception&) {
      throw DdsError("peers: '" + peer + "' has no valid port (expected IP or IP:PORT)");
    }
  }
  if (!rtps::IPLocator::setIPv4(locator, address) || !rtps::IPLocator::isIPv4(address)) {
    throw DdsError("peers: '" + peer + "' is not an IPv4 address (expected IP or IP:PORT)");
  }
  locator.port = port;
  return locator;
}

// The profile's transports as a list we can edit; a profile on builtin transports becomes the
// equivalent explicit SHM + UDPv4 pair.
void make_transports_explicit(fdds::DomainParticipantQos& qos) {
  if (!qos.transport().use_builtin_transports) return;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(
      std::make_shared<transport::SharedMemTransportDescriptor>());
  qos.transport().user_transports.push_back(
      std::make_shared<transport::UDPv4TransportDescriptor>());
}

void apply_transports(const Deployment& deployment, fdds::DomainParticipantQos& qos) {
  const bool edit_udp =
      !deployment.interfaces.empty() || deployment.discovery == DiscoveryMode::peers;
  if (deployment.shared_memory && !edit_udp) return;
  make_transports_explicit(qos);
  auto& transports = qos.transport().user_transports;
  std::vector<std::shared_ptr<transport::TransportDescriptorInterface>> kept;
  bool has_udp = false;
  for (const auto& descriptor : transports) {
    if (!deployment.shared_memory &&
        std::dynamic_pointer_cast<transport::SharedMemTransportDescriptor>(descriptor)) {
      continue;
    }
    if (const auto udp =
            std::dynamic_pointer_cast<transport::UDPv4TransportDescriptor>(descriptor)) {
      // A copy: the descriptor object is shared with the XML profile.
      auto edited = std::make_shared<transport::UDPv4TransportDescriptor>(*udp);
      if (!deployment.interfaces.empty()) edited->interfaceWhiteList = deployment.interfaces;
      if (deployment.discovery == DiscoveryMode::peers)
        edited->maxInitialPeersRange = kPeerParticipantsPerHost;
      kept.push_back(edited);
      has_udp = true;
      continue;
    }
    kept.push_back(descriptor);
  }
  if (!has_udp) {
    throw DdsError("the participant profile has no UDPv4 transport, which the " +
                   std::string(discovery_mode_name(deployment.discovery)) +
                   " profile / interface list needs");
  }
  transports = kept;
}

void apply_discovery(const Deployment& deployment, fdds::DomainParticipantQos& qos) {
  auto& builtin = qos.wire_protocol().builtin;
  switch (deployment.discovery) {
    case DiscoveryMode::multicast:
      return;  // the profile's SIMPLE discovery (and Fast DDS's ROS_DISCOVERY_SERVER override)
    case DiscoveryMode::server: {
      rtps::RemoteServerList_t servers;
      if (!transport::load_environment_server_info(deployment.discovery_servers, servers) ||
          servers.empty()) {
        throw DdsError("discovery servers '" + deployment.discovery_servers +
                       "' not understood (expected IP:PORT;IP:PORT, position = server id)");
      }
      builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
      builtin.discovery_config.m_DiscoveryServers = servers;
      return;
    }
    case DiscoveryMode::peers: {
      // A unicast metatraffic locator on every interface and no multicast one: Fast DDS then
      // announces itself only to the listed peers.
      rtps::Locator_t any;
      any.kind = LOCATOR_KIND_UDPv4;
      rtps::IPLocator::setIPv4(any, 0, 0, 0, 0);
      builtin.metatrafficUnicastLocatorList.clear();
      builtin.metatrafficMulticastLocatorList.clear();
      builtin.metatrafficUnicastLocatorList.push_back(any);
      builtin.initialPeersList.clear();
      builtin.initialPeersList.push_back(peer_locator("127.0.0.1"));  // this host's participants
      for (const auto& peer : deployment.peers)
        builtin.initialPeersList.push_back(peer_locator(peer));
      return;
    }
  }
}

std::mutex& deployment_mutex() {
  static std::mutex mutex;
  return mutex;
}

Deployment& stored_deployment() {
  static Deployment deployment;
  return deployment;
}

}  // namespace

std::optional<DiscoveryMode> parse_discovery_mode(const std::string& text) {
  if (text == "multicast") return DiscoveryMode::multicast;
  if (text == "server") return DiscoveryMode::server;
  if (text == "peers") return DiscoveryMode::peers;
  return std::nullopt;
}

const char* discovery_mode_name(DiscoveryMode mode) {
  switch (mode) {
    case DiscoveryMode::multicast:
      return "multicast";
    case DiscoveryMode::server:
      return "server";
    case DiscoveryMode::peers:
      return "peers";
  }
  return "?";
}

Deployment resolve_deployment(const std::string& role, const app::DeploymentOptions& cli,
                              const DeploymentSettings& config,
                              const char* (*getenv_fn)(const char*)) {
  if (getenv_fn == nullptr) getenv_fn = system_getenv;
  const auto env = [&](const char* name) { return env_value(getenv_fn, name); };
  Deployment deployment;
  deployment.role = role;

  const auto mode_text = first_of<std::string>(
      {{cli.discovery, "--discovery"},
       {config.discovery ? std::optional<std::string>(discovery_mode_name(*config.discovery))
                         : std::nullopt,
        "dds.discovery"},
       {env("GRINDID_DISCOVERY"), "GRINDID_DISCOVERY"}});
  if (mode_text.value) {
    const auto mode = parse_discovery_mode(*mode_text.value);
    if (!mode) {
      throw DdsError(mode_text.origin + ": unknown discovery profile '" + *mode_text.value +
                     "' (expected multicast, server or peers)");
    }
    deployment.discovery = *mode;
  }

  const auto interfaces = first_of<std::string>(
      {{config.interfaces, "dds.interfaces"}, {env("GRINDID_INTERFACES"), "GRINDID_INTERFACES"}});
  if (interfaces.value) deployment.interfaces = split_list(*interfaces.value);

  const auto servers =
      first_of<std::string>({{config.discovery_servers, "dds.discovery_servers"},
                             {env("ROS_DISCOVERY_SERVER"), "ROS_DISCOVERY_SERVER"}});
  if (deployment.discovery == DiscoveryMode::server) {
    if (!servers.value || split_list(*servers.value).empty()) {
      throw DdsError(
          "discovery profile 'server' needs the servers: dds.discovery_servers or "
          "ROS_DISCOVERY_SERVER (IP:PORT;IP:PORT, position = the fastdds discovery -i id)");
    }
    deployment.discovery_servers = *servers.value;
    rtps::RemoteServerList_t parsed;
    if (!transport::load_environment_server_info(deployment.discovery_servers, parsed) ||
        parsed.empty()) {
      throw DdsError(servers.origin + ": '" + deployment.discovery_servers +
                     "' not understood (expected IP:PORT;IP:PORT)");
    }
  }

  const auto peers =
      first_of<std::string>({{config.peers, "dds.peers"}, {env("GRINDID_PEERS"), "GRINDID_PEERS"}});
  if (deployment.discovery == DiscoveryMode::peers) {
    if (!peers.value || split_list(*peers.value).empty()) {
      throw DdsError(
          "discovery profile 'peers' needs the peer hosts: dds.peers or GRINDID_PEERS "
          "(IP[:PORT];IP[:PORT])");
    }
    deployment.peers = split_list(*peers.value);
    try {
      for (const auto& peer : deployment.peers) peer_locator(peer);
    } catch (const DdsError& error) {
      throw DdsError(peers.origin + ": " + error.what());
    }
  }

  const auto shm_env = env("GRINDID_SHARED_MEMORY");
  if (config.shared_memory) {
    deployment.shared_memory = *config.shared_memory;
  } else if (shm_env) {
    const auto value = parse_bool(*shm_env);
    if (!value)
      throw DdsError("GRINDID_SHARED_MEMORY: expected true or false, got '" + *shm_env + "'");
    deployment.shared_memory = *value;
  }

  const auto security = first_of<std::string>({{cli.security_dir, "--security"},
                                               {config.security_dir, "dds.security"},
                                               {env("GRINDID_SECURITY"), "GRINDID_SECURITY"}});
  if (security.value) {
    try {
      deployment.security = find_security_identity(*security.value, role);
    } catch (const DdsError& error) {
      throw DdsError(security.origin + ": " + error.what());
    }
  }

  const auto statistics_env = env("GRINDID_STATISTICS");
  if (cli.statistics) {
    deployment.statistics = true;
  } else if (config.statistics) {
    deployment.statistics = *config.statistics;
  } else if (statistics_env) {
    const auto value = parse_bool(*statistics_env);
    if (!value)
      throw DdsError("GRINDID_STATISTICS: expected true or false, got '" + *statistics_env + "'");
    deployment.statistics = *value;
  }
  return deployment;
}

void use_deployment(const std::string& role, const app::DeploymentOptions& cli,
                    const DeploymentSettings& config) {
  Deployment deployment = resolve_deployment(role, cli, config);
  std::string detail = discovery_mode_name(deployment.discovery);
  if (deployment.discovery == DiscoveryMode::server) detail += " " + deployment.discovery_servers;
  if (!deployment.interfaces.empty()) detail += ", interfaces allow-list set";
  if (!deployment.shared_memory) detail += ", shared memory off";
  if (deployment.statistics) detail += ", statistics topics on";
  if (deployment.discovery == DiscoveryMode::multicast && std::getenv("ROS_DISCOVERY_SERVER")) {
    detail += " (ROS_DISCOVERY_SERVER is set: Fast DDS makes the participant a client of " +
              std::string(std::getenv("ROS_DISCOVERY_SERVER")) + ")";
  }
  spdlog::info("discovery: {}; security: {}", detail,
               deployment.security ? "on, identity " + deployment.security->dir : "off");
  std::lock_guard<std::mutex> lock(deployment_mutex());
  stored_deployment() = std::move(deployment);
}

const Deployment& current_deployment() {
  std::lock_guard<std::mutex> lock(deployment_mutex());
  return stored_deployment();
}

void apply_deployment(const Deployment& deployment, fdds::DomainParticipantQos& qos) {
  apply_transports(deployment, qos);
  apply_discovery(deployment, qos);
  if (deployment.security) add_security_properties(*deployment.security, qos);
  if (deployment.statistics)
    qos.properties().properties().emplace_back("fastdds.statistics", kStatisticsTopics);
}

}  // namespace grindid::dds
