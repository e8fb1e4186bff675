// Every EstimatorConfig field must be settable from YAML: this reads the struct from the
// estimation header, so a field added there without a parser entry fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "grindid/config/estimator_entry.hpp"

namespace grindid::config {
namespace {

std::vector<std::string> header_fields() {
  std::ifstream in(GRINDID_ESTIMATOR_HEADER);
  std::stringstream text;
  text << in.rdbuf();
  const std::string source = text.str();
  const auto begin = source.find("struct EstimatorConfig {");
  const auto end = source.find("\n};", begin);
  EXPECT_NE(begin, std::string::npos);
  std::vector<std::string> fields;
  const std::regex member(R"(^\s+(?:double|int|bool|std::string|std::uint\w+)\s+(\w+)\s*[=;])");
  std::istringstream body(source.substr(begin, end - begin));
  for (std::string line; std::getline(body, line);) {
    std::smatch match;
    if (std::regex_search(line, match, member)) fields.push_back(match[1]);
  }
  return fields;
}

TEST(EstimatorKeysSync, EveryConfigFieldHasAYamlKey) {
  const auto fields = header_fields();
  EXPECT_GE(fields.size(), 20u);
  const auto& keys = estimator_keys();
  for (const auto& field : fields) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), field), keys.end())
        << "EstimatorConfig::" << field << " has no YAML key in estimator_entry.cpp";
  }
}

}  // namespace
}  // namespace grindid::config
