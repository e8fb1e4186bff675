#include "advisory_filter.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "captured_log.hpp"

namespace grindid::logger {
namespace {

store::AdvisoryRow valid_advisory() {
  store::AdvisoryRow a;
  a.source_id = "sim-3";
  a.epoch = 7;
  a.stamp_s = 12.5;
  a.severity = "warning";
  a.code = "power_above_limit";
  return a;
}

TEST(AdvisoryFilter, AdmitsWhatAnAdvisorSendsAndNamesWhatItRefuses) {
  EXPECT_EQ(advisory_defect(valid_advisory()), "");
  for (const char* severity : {"info", "alarm"}) {
    auto a = valid_advisory();
    a.severity = severity;
    EXPECT_EQ(advisory_defect(a), "") << severity;
  }
  auto a = valid_advisory();
  a.stamp_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(advisory_defect(a), "non-finite stamp_s");
  a.stamp_s = std::numeric_limits<double>::infinity();
  EXPECT_EQ(advisory_defect(a), "non-finite stamp_s");
  a = valid_advisory();
  a.code.clear();
  EXPECT_EQ(advisory_defect(a), "empty code");
  a = valid_advisory();
  a.source_id.clear();
  EXPECT_EQ(advisory_defect(a), "empty source_id");
  a = valid_advisory();
  a.severity = "WARNING";
  EXPECT_EQ(advisory_defect(a), "unknown severity 'WARNING'");
}

TEST(AdvisoryFilter, CountsEveryRefusalAndLogsOnlyTheFirstFewAndEvery1000th) {
  CapturedLog log;
  AdvisoryFilter filter;
  auto hostile = valid_advisory();
  hostile.severity = "panic";
  for (int i = 0; i < 2000; ++i) EXPECT_FALSE(filter.admit(hostile));
  EXPECT_TRUE(filter.admit(valid_advisory()));
  EXPECT_EQ(filter.refused(), 2000u);
  EXPECT_EQ(log.count("unknown severity 'panic'"), 5u + 2u) << log.text();
  EXPECT_EQ(log.count("2000 refused so far"), 1u) << log.text();
}

}  // namespace
}  // namespace grindid::logger
