#include "executable_path.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace grindid::launch {
namespace {

bool runnable(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error) && access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::string own_bin_dir() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find the launcher's own folder: " + error.message());
  return self.parent_path().string();
}

std::string resolve_executable(const std::string& name, const std::string& bin_dir) {
  const std::filesystem::path path(name);
  if (path.is_absolute()) {
    if (runnable(path)) return name;
    throw std::runtime_error("executable '" + name + "' does not exist or is not executable");
  }
  const auto beside = std::filesystem::path(bin_dir) / path;
  if (runnable(beside)) return beside.lexically_normal().string();
  if (name.find('/') == std::string::npos) {
    const char* search = std::getenv("PATH");
    std::istringstream dirs(search ? search : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
      if (!dir.empty() && runnable(std::filesystem::path(dir) / path)) {
        return (std::filesystem::path(dir) / path).string();
      }
    }
  }
  throw std::runtime_error("executable '" + name + "' not found in " + bin_dir +
                           (name.find('/') == std::string::npos ? " nor in PATH" : ""));
}

}  // namespace grindid::launch
