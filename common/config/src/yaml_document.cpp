#include "grindid/config/yaml_document.hpp"

#include <fstream>
#include <sstream>
#include <utility>

#include "grindid/config/config_error.hpp"

namespace grindid::config {

YamlDocument::YamlDocument(YAML::Node root, std::string file)
    : root_(std::move(root)), file_(std::move(file)) {}

YamlDocument YamlDocument::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "", "cannot open the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

YamlDocument YamlDocument::parse(const std::string& text, const std::string& name) {
  try {
    return YamlDocument(YAML::Load(text), name);
  } catch (const YAML::ParserException& error) {
    throw ConfigError(name, error.mark.line + 1, "", "YAML syntax error: " + error.msg);
  } catch (const YAML::Exception& error) {
    throw ConfigError(name, error.mark.is_null() ? 0 : error.mark.line + 1, "",
                      "YAML error: " + error.msg);
  }
}

int line_of(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

}  // namespace grindid::config
