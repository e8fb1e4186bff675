#include "grindid/config/config_error.hpp"

#include <utility>

namespace grindid::config {
namespace {

std::string compose(const std::string& file, int line, const std::string& key_path,
                    const std::string& message) {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!key_path.empty()) text += key_path + ": ";
  return text + message;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key_path,
                         const std::string& message)
    : std::runtime_error(compose(file, line, key_path, message)),
      file_(std::move(file)),
      line_(line),
      key_path_(std::move(key_path)) {}

}  // namespace grindid::config
