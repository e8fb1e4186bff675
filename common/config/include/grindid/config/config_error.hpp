// The one error type of configuration parsing: it always says where (file, line, key).
#pragma once

#include <stdexcept>
#include <string>

namespace grindid::config {

class ConfigError : public std::runtime_error {
 public:
  // what() is "FILE:LINE: key.path: message" ("FILE:LINE: message" without a key;
  // "FILE: ..." when the line is unknown, i.e. line <= 0).
  ConfigError(std::string file, int line, std::string key_path, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key_path() const { return key_path_; }

 private:
  std::string file_;
  int line_;
  std::string key_path_;
};

}  // namespace grindid::config
