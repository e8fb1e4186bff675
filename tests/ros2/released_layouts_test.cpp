// A released wire type never changes its layout in place (classic CDR and name-only type
// matching cannot tell two layouts of one name apart): every struct of idl/grindid.idl must be
// recorded in released_layouts.txt with exactly its current fields.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "interface_fields.hpp"

namespace grindid::test {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// "[Name]" headers, each followed by its .msg-style lines; '#' comments allowed.
std::map<std::string, MessageFields> parse_released(const std::string& text) {
  std::map<std::string, std::string> bodies;
  std::string current;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line.front() == '[' && line.back() == ']') {
      current = line.substr(1, line.size() - 2);
      if (bodies.count(current)) throw std::runtime_error("section [" + current + "] twice");
      bodies[current];
    } else if (!current.empty()) {
      bodies[current] += line + "\n";
    }
  }
  std::map<std::string, MessageFields> released;
  for (const auto& [name, body] : bodies) released[name] = parse_msg(body);
  return released;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += "\n  " + line;
  return text;
}

TEST(ReleasedLayouts, EveryIdlTypeIsRecordedWithExactlyItsReleasedLayout) {
  const auto idl = parse_idl_structs(read_text(GRINDID_IDL_FILE));
  const auto released = parse_released(read_text(GRINDID_RELEASED_LAYOUTS_FILE));
  ASSERT_FALSE(idl.empty());
  for (const auto& [name, fields] : idl) {
    const auto entry = released.find(name);
    ASSERT_NE(entry, released.end())
        << name << "_ is not in released_layouts.txt: record its layout there";
    const auto differences = compare(fields, entry->second);
    EXPECT_TRUE(differences.empty())
        << name << "_ differs from its released layout; give the changed type a new name "
        << "instead of changing it in place:" << joined(differences);
  }
}

TEST(ReleasedLayouts, AnInPlaceChangeIsCaught) {
  const auto released = parse_released("[S]\nuint64 seq\nfloat64 x\n");
  const auto same = parse_idl_structs("struct S_ {\n  unsigned long long seq;\n  double x;\n};\n");
  const auto grown = parse_idl_structs(
      "struct S_ {\n  unsigned long long seq;\n  double x;\n  double utc_s;\n};\n");
  EXPECT_TRUE(compare(same.at("S"), released.at("S")).empty());
  EXPECT_FALSE(compare(grown.at("S"), released.at("S")).empty());
}

}  // namespace
}  // namespace grindid::test
