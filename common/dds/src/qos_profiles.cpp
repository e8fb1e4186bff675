#include "grindid/dds/qos_profiles.hpp"

#include <spdlog/spdlog.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <filesystem>

#include "grindid/dds/error.hpp"

namespace grindid::dds {
namespace {

namespace fs = std::filesystem;

fs::path installed_qos_file() {
  std::error_code error;
  const auto exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return exe.parent_path().parent_path() / "share" / "grindid" / "qos.xml";
}

}  // namespace

std::string default_qos_file() {
  const fs::path source_tree(GRINDID_DEFAULT_QOS_FILE);
  if (fs::exists(source_tree)) return source_tree.string();
  const auto installed = installed_qos_file();
  if (!installed.empty() && fs::exists(installed)) return installed.string();
  return source_tree.string();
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
