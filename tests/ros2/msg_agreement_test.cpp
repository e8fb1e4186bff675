// ros2/grindid/msg/*.msg say what idl/grindid.idl says: one .msg per IDL struct (X_ -> X.msg),
// the same fields in the same order with the ROS 2 spelling of each IDL type, enums as uint32
// with their enumerators as constants. Both files are parsed, so renaming or adding a field on
// one side only fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "interface_fields.hpp"

namespace grindid::test {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += "\n  " + line;
  return text;
}

TEST(Ros2Messages, EveryIdlStructHasAnEquivalentMsgAndNoMsgIsExtra) {
  const auto idl = parse_idl_structs(read_text(GRINDID_IDL_FILE));
  ASSERT_FALSE(idl.empty());
  const fs::path msg_dir(GRINDID_ROS2_MSG_DIR);
  for (const auto& [name, fields] : idl) {
    const auto msg_file = msg_dir / (name + ".msg");
    ASSERT_TRUE(fs::exists(msg_file)) << "IDL struct " << name << "_ has no " << msg_file;
    const auto differences = compare(fields, parse_msg(read_text(msg_file)));
    EXPECT_TRUE(differences.empty()) << msg_file << " differs from the IDL:" << joined(differences);
  }
  for (const auto& entry : fs::directory_iterator(msg_dir)) {
    if (entry.path().extension() != ".msg") continue;
    EXPECT_TRUE(idl.count(entry.path().stem().string()))
        << entry.path() << " has no struct " << entry.path().stem().string() << "_ in the IDL";
  }
}

// The comparison itself notices drift (so the test above can fail).
TEST(Ros2Messages, ComparisonReportsAMissingFieldATypeChangeAndAMissingEnumerator) {
  const auto idl = parse_idl_structs(
      "module a {\nenum E_ { ONE, TWO };\n@final\nstruct S_ {\n  unsigned long long seq;\n"
      "  double x;  // comment\n  E_ state;\n};\n};\n");
  ASSERT_EQ(idl.count("S"), 1u);
  EXPECT_TRUE(compare(idl.at("S"), parse_msg("uint32 ONE=0\nuint32 TWO=1\nuint64 seq\n"
                                             "float64 x\nuint32 state\n"))
                  .empty());
  EXPECT_EQ(compare(idl.at("S"), parse_msg("uint32 ONE=0\nuint32 TWO=1\nuint64 seq\n"
                                           "uint32 state\n"))
                .size(),
            2u);  // x missing: state moves up, and one field only in the IDL
  EXPECT_EQ(compare(idl.at("S"), parse_msg("uint32 ONE=0\nuint32 TWO=1\nuint64 seq\n"
                                           "float32 x\nuint32 state\n"))
                .size(),
            1u);
  EXPECT_EQ(
      compare(idl.at("S"), parse_msg("uint32 ONE=0\nuint64 seq\nfloat64 x\nuint32 state\n")).size(),
      1u);
}

TEST(Ros2Messages, UnknownIdlConstructIsAnErrorNotASilentPass) {
  EXPECT_THROW(parse_idl_structs("struct S_ {\n  wchar c;\n};\n"), std::runtime_error);
  EXPECT_THROW(parse_idl_structs("union U switch (long) { case 1: long a; };"), std::runtime_error);
}

TEST(Ros2Messages, SequencesArraysAndBoundedStringsMapToTheirMsgSpelling) {
  const auto idl = parse_idl_structs(
      "struct S_ {\n sequence<double> a;\n sequence<long, 4> b;\n double c[3];\n"
      " string<8> d;\n};\n");
  EXPECT_TRUE(compare(idl.at("S"), parse_msg("float64[] a\nint32[<=4] b\nfloat64[3] c\n"
                                             "string<=8 d\n"))
                  .empty());
}

}  // namespace
}  // namespace grindid::test
