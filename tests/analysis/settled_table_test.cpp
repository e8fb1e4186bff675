#include "grindid/analysis/settled_table.hpp"

#include <gtest/gtest.h>

namespace grindid::analysis {
namespace {

SegmentSummary summary(int segment, double power, double h, double b, double n) {
  SegmentSummary s;
  s.segment = segment;
  s.power_w = power;
  s.samples = 100;
  s.stiffness_mean = h;
  s.stiffness_sd = 2.0;
  s.damping_mean = b;
  s.damping_sd = 0.5;
  s.exponent_mean = n;
  s.exponent_sd = 0.001;
  return s;
}

TEST(SettledTable, RowsPerSegmentColumnsPerEstimatorWithTruthAndErrors) {
  SettledTable table;
  table.estimators.push_back(
      {"ukf", {summary(0, 500, 16400, 222.2, 1.0), summary(1, 1500, 17900, 250.0, 1.0)}});
  table.estimators.push_back(
      {"rls-log", {summary(0, 500, 16564, 244.42, 1.01), summary(1, 1500, 17900, 257.8, 1.0)}});
  table.truth = {{16400, 222.2, 1.0}, {17900, 257.8, 1.0}};
  const std::string text = format_settled_table(table);

  EXPECT_NE(text.find("last 5 %"), std::string::npos) << text;
  EXPECT_NE(text.find("Damping b"), std::string::npos);
  EXPECT_NE(text.find("Stiffness h"), std::string::npos);
  EXPECT_NE(text.find("Exponent n"), std::string::npos);
  EXPECT_NE(text.find("truth"), std::string::npos);
  EXPECT_NE(text.find("rls-log"), std::string::npos);
  EXPECT_NE(text.find("222.20 ± 0.50 (+0.00 %)"), std::string::npos) << text;
  EXPECT_NE(text.find("244.42 ± 0.50 (+10.00 %)"), std::string::npos) << text;
  EXPECT_NE(text.find("250.00 ± 0.50 (-3.03 %)"), std::string::npos) << text;
  EXPECT_NE(text.find("16564.0 ± 2.0 (+1.00 %)"), std::string::npos) << text;
  EXPECT_NE(text.find("1.0100 ± 0.0010 (+1.00 %)"), std::string::npos) << text;
  EXPECT_NE(text.find("1500"), std::string::npos);
}

TEST(SettledTable, WithoutTruthThereIsNoTruthColumn) {
  SettledTable table;
  table.estimators.push_back({"rls", {summary(0, 2000, 18300, 310.2, 1.0)}});
  const std::string text = format_settled_table(table);
  EXPECT_EQ(text.find("truth"), std::string::npos) << text;
  EXPECT_EQ(text.find("%)"), std::string::npos) << text;
  EXPECT_NE(text.find("310.20 ± 0.50"), std::string::npos) << text;
}

TEST(SettledTable, ASegmentWithoutSettledValueSaysWhyInsteadOfANumber) {
  SettledTable table;
  auto partial = summary(0, 500, 16400, 222.2, 1.0);
  partial.status = SettledStatus::kIncomplete;
  partial.settled_samples = 20;
  partial.settled_estimates = 7;
  partial.updates = 40;
  auto idle = summary(1, 1500, 17900, 250.0, 1.0);
  idle.status = SettledStatus::kNoUpdates;
  table.estimators.push_back({"ukf", {partial, idle, summary(2, 2000, 18300, 310.2, 1.0)}});
  const std::string text = format_settled_table(table);
  EXPECT_EQ(text.find("222.20"), std::string::npos) << text;
  EXPECT_EQ(text.find("250.00"), std::string::npos) << text;
  EXPECT_NE(text.find("incomplete"), std::string::npos) << text;
  EXPECT_NE(text.find("no updates"), std::string::npos) << text;
  EXPECT_NE(text.find("310.20 ± 0.50"), std::string::npos) << text;
  const auto missing = segments_without_settled_value(table);
  ASSERT_EQ(missing.size(), 2u);
  EXPECT_EQ(missing[0],
            "ukf segment 0: incomplete (7 of 20 settled-window samples answered, 40 updates)");
  EXPECT_NE(missing[1].find("ukf segment 1: no updates"), std::string::npos);
}

TEST(SettledTable, NoSegments) {
  SettledTable table;
  table.estimators.push_back({"rls", {}});
  EXPECT_NE(format_settled_table(table).find("no contact segments"), std::string::npos);
}

TEST(SettledTable, TruthFromSegments) {
  const auto truth = truth_from_segments({summary(0, 500, 16400, 222.2, 1.5)});
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_DOUBLE_EQ(truth[0].damping, 222.2);
  EXPECT_DOUBLE_EQ(truth[0].exponent, 1.5);
}

}  // namespace
}  // namespace grindid::analysis
