// Runs a parse on YAML text and returns the ConfigError message ("" when it parsed).
#pragma once

#include <functional>
#include <string>

#include "grindid/config/config_error.hpp"
#include "grindid/config/mapping_reader.hpp"

namespace grindid::config::test {

inline std::string error_of(const std::string& yaml,
                            const std::function<void(const MappingReader&)>& parse) {
  try {
    const YamlDocument doc = YamlDocument::parse(yaml, "test.yaml");
    parse(MappingReader(doc, doc.root(), ""));
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

}  // namespace grindid::config::test
