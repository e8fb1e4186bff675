#include "grindid/config/mapping_reader.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "config_test_support.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::config {
namespace {

using test::error_of;

TEST(MappingReader, ReadsTypedValues) {
  const YamlDocument doc =
      YamlDocument::parse("a: 1.5\nb: 7\nc: hello\nd: true\ne:\n  f: 2\n", "t.yaml");
  MappingReader root(doc, doc.root(), "");
  EXPECT_DOUBLE_EQ(root.required<double>("a"), 1.5);
  EXPECT_EQ(root.required<int>("b"), 7);
  EXPECT_EQ(root.required<std::string>("c"), "hello");
  EXPECT_TRUE(root.required<bool>("d"));
  EXPECT_EQ(root.child("e").required<std::uint64_t>("f"), 2u);
  EXPECT_EQ(root.optional<double>("missing", 4.0), 4.0);
  EXPECT_FALSE(root.has("missing"));
  EXPECT_NO_THROW(root.reject_unknown_keys());
}

TEST(MappingReader, MissingKeyNamesFileLineAndKey) {
  const std::string message = error_of("top:\n  present: 1\n", [](const MappingReader& r) {
    r.child("top").required<double>("absent");
  });
  EXPECT_EQ(message, "test.yaml:2: top.absent: missing required key");
}

TEST(MappingReader, SignedRangesNameTheKey) {
  EXPECT_EQ(error_of("a: 1\nperiod: 0\n",
                     [](const MappingReader& r) { r.optional_positive<double>("period", 1.0); }),
            "test.yaml:2: period: must be > 0");
  EXPECT_EQ(error_of("count: -1\n",
                     [](const MappingReader& r) { r.optional_non_negative<int>("count", 0); }),
            "test.yaml:1: count: must be >= 0");
  EXPECT_EQ(error_of("count: 0\n",
                     [](const MappingReader& r) {
                       EXPECT_EQ(r.optional_non_negative<int>("count", 3), 0);
                       EXPECT_EQ(r.optional_positive<double>("absent", 2.5), 2.5);
                     }),
            "");
}

TEST(MappingReader, WrongTypeNamesTheValueLine) {
  const std::string message = error_of("a: 1\nrate: fast\n", [](const MappingReader& r) {
    r.required<double>("a");
    r.required<double>("rate");
  });
  EXPECT_EQ(message, "test.yaml:2: rate: expected a finite number, got 'fast'");
  EXPECT_NE(error_of("n: 1.5\n", [](const MappingReader& r) { r.required<int>("n"); })
                .find("test.yaml:1: n: expected an integer"),
            std::string::npos);
  EXPECT_NE(error_of("n: -3\n", [](const MappingReader& r) { r.required<std::uint64_t>("n"); })
                .find("test.yaml:1: n: expected a non-negative integer"),
            std::string::npos);
  EXPECT_NE(error_of("n: [1, 2]\n", [](const MappingReader& r) { r.required<double>("n"); })
                .find("got a sequence"),
            std::string::npos);
  EXPECT_NE(error_of("n: .nan\n", [](const MappingReader& r) { r.required<double>("n"); })
                .find("expected a finite number"),
            std::string::npos);
  EXPECT_NE(error_of("n: maybe\n", [](const MappingReader& r) { r.required<bool>("n"); })
                .find("expected true or false"),
            std::string::npos);
}

TEST(MappingReader, UnknownKeyIsReportedWithItsLine) {
  const std::string message = error_of("a: 1\nb: 2\n\nsome_typo: 3\n", [](const MappingReader& r) {
    r.required<double>("a");
    r.optional<double>("b", 0.0);
    r.optional<double>("c", 0.0);
    r.reject_unknown_keys();
  });
  EXPECT_EQ(message, "test.yaml:4: some_typo: unknown key (expected one of: a, b, c)");
}

TEST(MappingReader, UnknownKeysInChildrenAndSequencesAreFound) {
  const std::string nested =
      error_of("outer:\n  inner:\n    ok: 1\n    bad: 2\n", [](const MappingReader& r) {
        r.child("outer").child("inner").required<int>("ok");
        r.reject_unknown_keys();
      });
  EXPECT_EQ(nested.rfind("test.yaml:4: outer.inner.bad: unknown key", 0), 0u) << nested;

  const std::string listed =
      error_of("items:\n  - {x: 1}\n  - {x: 2, y: 3}\n", [](const MappingReader& r) {
        for (const auto& item : r.sequence("items")) {
          item.required<int>("x");
        }
        r.reject_unknown_keys();
      });
  EXPECT_EQ(listed.rfind("test.yaml:3: items[1].y: unknown key", 0), 0u) << listed;
}

TEST(MappingReader, ShapeErrors) {
  EXPECT_NE(error_of("a: 1\n", [](const MappingReader& r) { r.child("a"); })
                .find("test.yaml:1: a: expected a mapping"),
            std::string::npos);
  EXPECT_NE(error_of("items: 3\n", [](const MappingReader& r) { r.sequence("items"); })
                .find("items: expected a sequence"),
            std::string::npos);
  EXPECT_NE(error_of("items:\n  - 1\n", [](const MappingReader& r) { r.sequence("items"); })
                .find("test.yaml:2: items[0]: expected a mapping"),
            std::string::npos);
}

TEST(YamlDocument, SyntaxErrorHasTheLine) {
  try {
    YamlDocument::parse("a: 1\nb: [1, 2\nc: 3\n", "broken.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("broken.yaml:", 0), 0u) << error.what();
    EXPECT_GE(error.line(), 2);
    EXPECT_NE(std::string(error.what()).find("syntax error"), std::string::npos);
  }
}

TEST(YamlDocument, MissingFileIsAConfigError) {
  try {
    YamlDocument::load("/nonexistent/grindid.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("/nonexistent/grindid.yaml: cannot open", 0), 0u)
        << error.what();
  }
}

TEST(YamlDocument, LoadKeepsThePathForErrors) {
  const grindid::test::ScratchDir scratch("mapping-reader");
  const auto path = scratch.path() / "config.yaml";
  std::ofstream(path) << "# comment\nkey: 1\nextra: 2\n";
  const YamlDocument doc = YamlDocument::load(path.string());
  MappingReader root(doc, doc.root(), "");
  root.required<int>("key");
  try {
    root.reject_unknown_keys();
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.file(), path.string());
    EXPECT_EQ(error.line(), 3);
    EXPECT_EQ(error.key_path(), "extra");
  }
}

TEST(MappingReader, RootMustBeAMapping) {
  const YamlDocument doc = YamlDocument::parse("- 1\n- 2\n", "list.yaml");
  EXPECT_THROW(MappingReader(doc, doc.root(), ""), ConfigError);
  const YamlDocument empty = YamlDocument::parse("", "empty.yaml");
  EXPECT_THROW(MappingReader(empty, empty.root(), ""), ConfigError);
}

}  // namespace
}  // namespace grindid::config
