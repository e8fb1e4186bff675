#include "grindid/dds/qos_profiles.hpp"

#include <spdlog/spdlog.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <filesystem>
#include <vector>

#include "grindid/dds/error.hpp"

namespace grindid::dds {
namespace {

namespace fs = std::filesystem;

// The folder of the running executable; empty when /proc is not mounted.
fs::path executable_dir() {
  std::error_code error;
  const auto exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return exe.parent_path();
}

}  // namespace

std::vector<std::string> qos_search_path() {
  std::vector<std::string> candidates;
  const auto bin = executable_dir();
  // <prefix>/etc/grindid: an install under /opt or /usr/local, and the build tree (configure
  // copies configs/qos.xml to <build>/etc/grindid next to <build>/bin).
  if (!bin.empty()) candidates.push_back((bin.parent_path() / "etc/grindid/qos.xml").string());
  // The machine's copy of a /usr install (the .deb): the plant edits this one.
  candidates.push_back("/etc/grindid/qos.xml");
  // The pristine copy every install ships.
  if (!bin.empty()) candidates.push_back((bin.parent_path() / "share/grindid/qos.xml").string());
  return candidates;
}

std::string default_qos_file() {
  const auto candidates = qos_search_path();
  for (const auto& candidate : candidates) {
    if (fs::is_regular_file(candidate)) return candidate;
  }
  std::string searched;
  for (const auto& candidate : candidates) searched += (searched.empty() ? "" : ", ") + candidate;
  throw DdsError(
      "no QoS profiles file: give --qos, dds.qos_file or FASTRTPS_DEFAULT_PROFILES_FILE "
      "(searched " +
      searched + ")");
}

std::string resolve_qos_file(const std::string& from_cli, const std::string& from_config) {
  if (!from_cli.empty()) return from_cli;
  if (!from_config.empty()) return from_config;
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env && *env) return env;
  return default_qos_file();
}

void load_qos_profiles(const std::string& path) {
  if (!fs::is_regular_file(path)) throw DdsError("QoS profiles file '" + path + "' not found");
  const auto code =
      eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(
          path);
  if (code != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw DdsError("Fast DDS rejected the QoS profiles file '" + path +
                   "' (see the Fast DDS messages above)");
  }
  spdlog::debug("QoS profiles loaded from {}", path);
}

}  // namespace grindid::dds
