#include <gtest/gtest.h>

#include "grindid/io/contact_csv_reader.hpp"
#include "io_test_support.hpp"

namespace grindid::io {
namespace {

using config::ColumnSpec;
using config::InputMapping;

// Lines 3 and 5 to 10 are malformed.
const char* kBadFile =
    "t,x,F,contact\n"     // 1
    "0.0,0.001,10,1\n"    // 2 ok
    "0.1,0.001,10\n"      // 3 too few fields
    "0.2,0.001,10,1\n"    // 4 ok
    "0.3,abc,10,1\n"      // 5 not a number
    "0.4,0.001,nan,1\n"   // 6 NaN
    "0.5,0.001,10,2\n"    // 7 contact not 0/1
    "0.2,0.001,10,1\n"    // 8 time goes back
    "0.6,0.001,inf,0\n"   // 9 infinite
    "0.7,0.001,11,0,5\n"  // 10 too many fields
    "0.8,0.001,12,0\n";   // 11 ok

InputMapping mapping(InputMapping::OnMalformed policy) {
  InputMapping m;
  m.time = {"t", 1.0};
  m.penetration = {"x", 1.0};
  m.velocity = std::nullopt;
  m.force = {"F", 1.0};
  m.in_contact = ColumnSpec{"contact", 1.0};
  m.on_malformed = policy;
  return m;
}

TEST(MalformedRows, SkipPolicyCountsAndReportsEachWithItsLine) {
  test::TempFile file("grindid_malformed_skip", kBadFile);
  std::vector<std::string> reported;
  ContactCsvReader reader(file.path(), mapping(InputMapping::OnMalformed::kSkip),
                          [&](const std::string& reason) { reported.push_back(reason); });
  std::vector<std::size_t> good_lines;
  while (const auto record = reader.next()) good_lines.push_back(record->line);
  EXPECT_EQ(good_lines, (std::vector<std::size_t>{2, 4, 11}));
  EXPECT_EQ(reader.rows_read(), 3u);
  EXPECT_EQ(reader.rows_skipped(), 7u);
  EXPECT_EQ(reader.skip_reasons(), reported);
  ASSERT_EQ(reported.size(), 7u);
  const std::string p = file.path();
  EXPECT_EQ(reported[0], p + ":3: expected 4 fields, got 3");
  EXPECT_EQ(reported[1], p + ":5: column 'x': 'abc' is not a number");
  EXPECT_EQ(reported[2], p + ":6: column 'F': non-finite value 'nan'");
  EXPECT_EQ(reported[3], p + ":7: column 'contact': expected 0 or 1, got '2'");
  EXPECT_EQ(reported[4].rfind(p + ":8: time 0.2 does not increase", 0), 0u) << reported[4];
  EXPECT_EQ(reported[5], p + ":9: column 'F': non-finite value 'inf'");
  EXPECT_EQ(reported[6], p + ":10: expected 4 fields, got 5");
}

TEST(MalformedRows, FailPolicyThrowsAtTheFirstBadLine) {
  test::TempFile file("grindid_malformed_fail", kBadFile);
  ContactCsvReader reader(file.path(), mapping(InputMapping::OnMalformed::kFail));
  try {
    // The velocity is differentiated, so the reader looks ahead: line 3 may already fail
    // while line 2's record is being completed.
    while (reader.next()) {
    }
    FAIL() << "no error";
  } catch (const CsvError& error) {
    EXPECT_EQ(error.line(), 3u);
    EXPECT_EQ(std::string(error.what()), file.path() + ":3: expected 4 fields, got 3");
  }
}

TEST(MalformedRows, SeqCountsAcceptedRowsOnly) {
  test::TempFile file("grindid_malformed_seq", kBadFile);
  const auto records = read_contact_csv(file.path(), mapping(InputMapping::OnMalformed::kSkip));
  ASSERT_EQ(records.size(), 3u);
  for (std::size_t i = 0; i < records.size(); ++i) EXPECT_EQ(records[i].seq, i);
}

TEST(MalformedRows, SkippedRowsStillWorkWithDifferentiatedVelocity) {
  // No velocity column: the differentiator sees only the accepted rows.
  std::string text = "t,x,F,contact\n";
  for (int i = 0; i < 100; ++i) {
    text += std::to_string(i * 0.01) + "," + std::to_string(0.5 * i * 0.01) + ",10,1\n";
    if (i == 50) text += "bad,row,here,1\n";
  }
  test::TempFile file("grindid_malformed_velocity", text);
  ContactCsvReader reader(file.path(), mapping(InputMapping::OnMalformed::kSkip));
  std::size_t count = 0;
  while (const auto r = reader.next()) {
    EXPECT_NEAR(r->velocity_mps, 0.5, 1e-6) << "line " << r->line;
    ++count;
  }
  EXPECT_EQ(count, 100u);
  EXPECT_EQ(reader.rows_skipped(), 1u);
  EXPECT_TRUE(reader.velocity_differentiated());
}

// Time steps of 1e-300 s: the measured rate sizes the preprocessing's kernels and decimation, and
// must be a clear error at the row where it is measured, not an overflowing conversion.
TEST(MalformedRows, AbsurdInputRateIsACsvError) {
  std::string text = "t,x,F\n";
  for (int i = 0; i < 40; ++i) text += std::to_string(i) + "e-300,0.001,10\n";
  test::TempFile file("grindid_absurd_rate", text);
  InputMapping m = mapping(InputMapping::OnMalformed::kSkip);
  m.in_contact = std::nullopt;
  m.preprocess.output_rate_hz = 500.0;
  try {
    read_contact_csv(file.path(), m);
    FAIL() << "a 1e300 Hz input was accepted";
  } catch (const CsvError& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind(file.path() + ":", 0), 0u) << what;
    EXPECT_NE(what.find("Hz the preprocessing supports"), std::string::npos) << what;
  }
}

// A finite field can overflow when scaled to SI; the row is malformed, not an infinite force.
TEST(MalformedRows, ValueThatOverflowsWhenScaledIsMalformed) {
  test::TempFile file("grindid_scaled_overflow",
                      "t,x,F,contact\n0.0,0.001,10,1\n0.1,1e308,10,1\n0.2,0.001,10,1\n");
  InputMapping m = mapping(InputMapping::OnMalformed::kSkip);
  m.penetration = {"x", 1.0e3};
  std::vector<std::string> reported;
  const auto records = read_contact_csv(
      file.path(), m, [&](const std::string& reason) { reported.push_back(reason); });
  EXPECT_EQ(records.size(), 2u);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0],
            file.path() + ":3: column 'x': '1e308' times its scale is not a finite number");
}

}  // namespace
}  // namespace grindid::io
