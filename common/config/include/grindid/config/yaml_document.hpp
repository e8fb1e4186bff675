// A parsed YAML file that remembers its name, so every later error can say where it came from.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace grindid::config {

class YamlDocument {
 public:
  // Throws ConfigError for a missing/unreadable file or a syntax error (with its line).
  static YamlDocument load(const std::string& path);
  // Parses text; `name` stands in for the file name in errors (tests, embedded defaults).
  static YamlDocument parse(const std::string& text, const std::string& name);

  YAML::Node root() const { return root_; }
  const std::string& file() const { return file_; }

 private:
  YamlDocument(YAML::Node root, std::string file);

  YAML::Node root_;
  std::string file_;
};

// 1-based line of a node, or 0 when yaml-cpp has no position for it.
int line_of(const YAML::Node& node);

}  // namespace grindid::config
