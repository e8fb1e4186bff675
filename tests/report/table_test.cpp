#include "grindid/report/table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "grindid/report/base64.hpp"
#include "text_formats.hpp"

namespace grindid::report {
namespace {

Table sample_table() {
  Table t;
  t.name = "demo";
  t.title = "Demo \"table\"";
  t.note = "a note, with <html>";
  t.columns = {{"name", "Name"}, {"value", "Value", 4}, {"count", "Count"}, {"ok", "OK"}};
  t.add_row({std::string("a,b \"quoted\""), 16400.0, std::int64_t{3}, true});
  t.add_row({std::string("line\nbreak"), number(NAN), std::int64_t{-1}, Cell{}});
  return t;
}

TEST(Table, RejectsRowsOfTheWrongWidth) {
  Table t = sample_table();
  EXPECT_THROW(t.add_row({1.0}), std::logic_error);
  EXPECT_EQ(t.column_index("count"), 2u);
  EXPECT_THROW(t.column_index("nope"), std::out_of_range);
}

TEST(Table, CsvRoundTripsThroughAStrictParser) {
  const auto rows = testing::parse_csv(render_csv(sample_table()));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"name", "value", "count", "ok"}));
  EXPECT_EQ(rows[1][0], "a,b \"quoted\"");
  EXPECT_DOUBLE_EQ(std::stod(rows[1][1]), 16400.0);
  EXPECT_EQ(rows[2][0], "line\nbreak");
  EXPECT_EQ(rows[2][1], "");  // NaN is an empty field
  EXPECT_EQ(rows[2][3], "");
}

TEST(Table, JsonIsValidAndUsesNullForMissing) {
  const std::string json = render_json(sample_table());
  testing::JsonChecker checker(json);
  EXPECT_NO_THROW(checker.check());
  EXPECT_NE(json.find("\"value\":null"), std::string::npos);
  EXPECT_NE(json.find("\"ok\":true"), std::string::npos);
  EXPECT_NE(json.find("\\\"quoted\\\""), std::string::npos);
}

TEST(Table, JsonCheckerRejectsBrokenJson) {
  testing::JsonChecker broken("{\"a\": [1, 2,]}");
  EXPECT_THROW(broken.check(), std::runtime_error);
  testing::JsonChecker nan_value("{\"a\": nan}");
  EXPECT_THROW(nan_value.check(), std::runtime_error);
}

TEST(Table, TextAlignsColumnsAndFormatsNumbers) {
  const std::string text = render_text(sample_table());
  EXPECT_NE(text.find("Demo \"table\""), std::string::npos);
  EXPECT_NE(text.find("16400"), std::string::npos);
  EXPECT_NE(text.find("yes"), std::string::npos);
  EXPECT_EQ(format_cell(222.2, 4), "222.2");
  EXPECT_EQ(format_cell(0.012345, 3), "0.0123");
  EXPECT_EQ(format_cell(2.5e7, 3), "2.50e+07");
}

TEST(Table, HtmlEscapesText) {
  const std::string html = render_html(sample_table());
  EXPECT_NE(html.find("&lt;html&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<html>"), std::string::npos);
}

TEST(Base64, MatchesRfc4648Vectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode(std::string("\x89PNG", 4)), "iVBORw==");
}

}  // namespace
}  // namespace grindid::report
