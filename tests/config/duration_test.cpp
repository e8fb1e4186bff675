// The one duration reader: unit from the key's suffix, bounds, the file:line of a bad value.
#include "grindid/config/duration.hpp"

#include <gtest/gtest.h>

#include "grindid/config/yaml_document.hpp"

namespace grindid::config {
namespace {

using std::chrono::milliseconds;

TEST(Duration, SecondsAndMillisecondsKeysGiveMilliseconds) {
  const auto doc = YamlDocument::parse("wait_s: 1.2345\nquiet_ms: 250\n", "d.yaml");
  const MappingReader root(doc, doc.root(), "");
  EXPECT_EQ(optional_duration(root, "wait_s", milliseconds(7)), milliseconds(1235));
  EXPECT_EQ(optional_duration(root, "quiet_ms", milliseconds(7)), milliseconds(250));
  EXPECT_EQ(optional_duration(root, "absent_s", milliseconds(7)), milliseconds(7));
}

TEST(Duration, ZeroOrNegativeIsAnErrorAtTheKeyUnlessAllowed) {
  const auto doc = YamlDocument::parse("a_s: 0\nb_ms: -1\n", "d.yaml");
  const MappingReader root(doc, doc.root(), "");
  try {
    optional_duration(root, "a_s", milliseconds(1));
    FAIL() << "zero accepted";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("d.yaml:1"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("must be > 0 (seconds)"), std::string::npos);
  }
  EXPECT_EQ(optional_duration(root, "a_s", milliseconds(1), DurationBound::non_negative),
            milliseconds(0));
  EXPECT_THROW(optional_duration(root, "b_ms", milliseconds(1), DurationBound::non_negative),
               ConfigError);
}

TEST(Duration, KeyWithoutUnitIsAProgrammingError) {
  const auto doc = YamlDocument::parse("timeout: 3\n", "d.yaml");
  const MappingReader root(doc, doc.root(), "");
  EXPECT_THROW(optional_duration(root, "timeout", milliseconds(1)), std::logic_error);
}

TEST(Duration, SecondsRoundToTheNearestMillisecond) {
  EXPECT_EQ(milliseconds_from_seconds(0.0004), milliseconds(0));
  EXPECT_EQ(milliseconds_from_seconds(0.0006), milliseconds(1));
  EXPECT_EQ(milliseconds_from_seconds(2.5), milliseconds(2500));
}

}  // namespace
}  // namespace grindid::config
