// Finds one role's DDS-Security files (the layout deploy/security/setup.sh writes) and turns
// them into the participant properties of Fast DDS's builtin plugins.
#include <filesystem>

#include "grindid/dds/deployment.hpp"
#include "grindid/dds/error.hpp"
#include "security_properties.hpp"

namespace grindid::dds {
namespace {

namespace fs = std::filesystem;

std::string required_file(const fs::path& dir, const char* name, const std::string& role) {
  const fs::path file = dir / name;
  if (!fs::is_regular_file(file)) {
    throw DdsError("DDS-Security: " + file.string() + " missing for role '" + role +
                   "' (make the folder with deploy/security/setup.sh DIR)");
  }
  return fs::absolute(file).lexically_normal().string();
}

}  // namespace

SecurityIdentity find_security_identity(const std::string& dir, const std::string& role) {
  if (!fs::is_directory(dir)) throw DdsError("DDS-Security: folder '" + dir + "' not found");
  fs::path role_dir = dir;
  if (!fs::is_regular_file(role_dir / "cert.pem")) role_dir /= role;
  if (!fs::is_directory(role_dir)) {
    throw DdsError("DDS-Security: no identity for role '" + role + "' in '" + dir + "' (expected " +
                   role_dir.string() + "/, made by deploy/security/setup.sh)");
  }
  SecurityIdentity identity;
  identity.role = role;
  identity.dir = role_dir.string();
  identity.ca = required_file(role_dir, "ca.pem", role);
  identity.certificate = required_file(role_dir, "cert.pem", role);
  identity.private_key = required_file(role_dir, "key.pem", role);
  identity.governance = required_file(role_dir, "governance.p7s", role);
  identity.permissions = required_file(role_dir, "permissions.p7s", role);
  return identity;
}

void add_security_properties(const SecurityIdentity& identity, fdds::DomainParticipantQos& qos) {
  auto& properties = qos.properties().properties();
  const auto add = [&](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  // Fast DDS takes file:// URIs; with an absolute path that is file:///abs/path.
  const auto file = [](const std::string& path) { return "file://" + path; };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", file(identity.ca));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(identity.certificate));
  add("dds.sec.auth.builtin.PKI-DH.private_key", file(identity.private_key));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", file(identity.ca));
  add("dds.sec.access.builtin.Access-Permissions.governance", file(identity.governance));
  add("dds.sec.access.builtin.Access-Permissions.permissions", file(identity.permissions));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace grindid::dds
