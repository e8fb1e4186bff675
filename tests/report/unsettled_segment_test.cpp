// The report gives no settled value to a segment an estimator did not answer to its end, or in
// which it never updated, and says so in its tables.
#include <gtest/gtest.h>

#include <cmath>

#include "grindid/report/report_tables.hpp"
#include "grindid/report/run_report.hpp"
#include "grindid/store/database.hpp"
#include "test_database.hpp"

namespace grindid::report {
namespace {

const SegmentMetrics& metrics_of(const SourceAnalysis& a, int segment, const std::string& id) {
  for (const auto& m : a.metrics) {
    if (m.segment == segment && m.estimator_id == id) return m;
  }
  throw std::runtime_error("no metrics for " + id);
}

TEST(UnsettledSegments, IncompleteAndUpdatelessSegmentsHaveNoSettledValue) {
  const std::string path = testing::cached_database("unsettled", [](const std::string& p) {
    testing::TestDatabase db(p);
    testing::fill_run_with_unsettled_segments(db, db.add_run("2024-05-01T00:00:00Z"));
  });
  store::Database db(path, store::Database::Mode::kReadOnly);
  store::SqliteReader reader(db);
  const RunReport r = analyse_run(reader, 1, AnalysisOptions{});
  ASSERT_EQ(r.analyses.size(), 1u);
  const SourceAnalysis& a = r.analyses[0];
  ASSERT_EQ(a.segments.size(), 3u);

  for (const std::string id : {"ukf-a", "rls-b"}) {
    const auto& m = metrics_of(a, 0, id);
    EXPECT_EQ(m.settled_status, analysis::SettledStatus::kComplete) << id;
    EXPECT_TRUE(std::isfinite(m.damping.settled.mean)) << id;
  }
  const auto& half = metrics_of(a, 1, "rls-b");
  EXPECT_EQ(half.settled_status, analysis::SettledStatus::kIncomplete);
  EXPECT_GT(half.updates, 0u);
  EXPECT_TRUE(std::isnan(half.damping.settled.mean));
  EXPECT_TRUE(std::isnan(half.stiffness.settled.mean));
  EXPECT_EQ(metrics_of(a, 1, "ukf-a").settled_status, analysis::SettledStatus::kComplete);

  const auto& idle = metrics_of(a, 2, "ukf-a");
  EXPECT_EQ(idle.settled_status, analysis::SettledStatus::kNoUpdates);
  EXPECT_EQ(idle.updates, 0u);
  EXPECT_TRUE(std::isnan(idle.damping.settled.mean));
  EXPECT_TRUE(std::isfinite(idle.damping.truth));  // the truth is still shown

  // Settled windows are not compared against a partial one; the verdict names the missing ones.
  for (const auto& c : a.comparisons) {
    if (c.segment == 0) {
      EXPECT_TRUE(std::isfinite(c.damping.mean));
    } else {
      EXPECT_TRUE(std::isnan(c.damping.mean)) << "segment " << c.segment;
    }
  }
  ASSERT_EQ(a.verdicts.size(), 3u);
  EXPECT_EQ(a.verdicts[0].find("no settled value"), std::string::npos) << a.verdicts[0];
  EXPECT_NE(a.verdicts[1].find("no settled value: rls-b incomplete"), std::string::npos)
      << a.verdicts[1];
  EXPECT_NE(a.verdicts[2].find("no settled value: ukf-a no updates"), std::string::npos)
      << a.verdicts[2];

  std::size_t incomplete = 0, no_updates = 0;
  for (const auto& table : all_tables(a, {}, AnalysisOptions{}.confidence)) {
    for (const auto& row : table.rows) {
      for (const auto& cell : row) {
        if (const auto* s = std::get_if<std::string>(&cell)) {
          incomplete += *s == "incomplete" ? 1 : 0;
          no_updates += *s == "no updates" ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GE(incomplete, 2u);  // the settled table's status column and Table 2's cells
  EXPECT_GE(no_updates, 2u);
}

}  // namespace
}  // namespace grindid::report
