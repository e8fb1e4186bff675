// The run's advisories in the report (counts per code and severity first, then the list by
// sample time, in the text, CSV, JSON and HTML) and in grindid-summary (one line per code);
// a run without any, or a file from before the table, says "no advisories".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "grindid/report/run_report.hpp"
#include "grindid/store/database.hpp"
#include "grindid/store/store_reader.hpp"
#include "support/scratch_dir.hpp"
#include "test_database.hpp"
#include "text_formats.hpp"

namespace grindid::report {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One short level; run 1 with three advisories (recorded out of time order), run 2 without.
std::string database_with_advisories() {
  return testing::cached_database("advisories", [](const std::string& path) {
    testing::TestDatabase db(path);
    testing::SyntheticRun run;
    run.levels = {{2500, 2.0e4, 300.0}};
    testing::fill_synthetic_run(db, db.add_run("2024-06-01T00:00:00Z"), run);
    db.add_run("2024-06-02T00:00:00Z");
    testing::add_advisories_table(db);
    db.exec(R"(
INSERT INTO advisories VALUES
  (1, 'x', 'sim-7', 0, '', 4.5, 'warning', 'power_above_limit', 'late one', 2500, 0, 2000),
  (1, 'x', 'sim-7', 0, 'rls-b', 3.25, 'warning', 'fit_degraded', 'rls-b fits badly', 0.4, 0.1,
   0.1),
  (1, 'x', 'sim-7', 0, '', 1.5, 'warning', 'power_above_limit', 'early one', 2500, 0, 2000);
)");
  });
}

RunReport analyse(std::int64_t run_id) {
  store::Database db(database_with_advisories(), store::Database::Mode::kReadOnly);
  store::SqliteReader reader(db);
  return analyse_run(reader, run_id, AnalysisOptions{});
}

TEST(AdvisoryReport, CountsLeadAndTheListIsSortedBySampleTime) {
  const RunReport report = analyse(1);
  ASSERT_EQ(report.advisory_tables.size(), 2u);
  const Table& counts = report.advisory_tables[0];
  ASSERT_EQ(counts.rows.size(), 2u);
  EXPECT_EQ(std::get<std::string>(counts.rows[0][0]), "fit_degraded");
  EXPECT_EQ(std::get<std::int64_t>(counts.rows[1][2]), 2);
  const Table& list = report.advisory_tables[1];
  ASSERT_EQ(list.rows.size(), 3u);
  const auto message = list.column_index("message");
  EXPECT_EQ(std::get<std::string>(list.rows[0][message]), "early one");
  EXPECT_EQ(std::get<std::string>(list.rows[1][message]), "rls-b fits badly");
  EXPECT_EQ(std::get<std::string>(list.rows[2][message]), "late one");
  EXPECT_EQ(std::get<double>(list.rows[2][list.column_index("limit")]), 2000.0);
  EXPECT_NE(summary_text(report).find(
                "advisories: 1 fit_degraded (warning), 2 power_above_limit (warning)"),
            std::string::npos)
      << summary_text(report);

  const grindid::test::ScratchDir out("advisory-report");
  ReportOptions options;
  options.plots.enabled = false;
  const WrittenFiles files = write_run_report(report, options, out.path());
  const std::string text = read_file(files.text);
  const auto counted = text.find("Advisories per code and severity");
  const auto listed = text.find("Advisories by sample time");
  ASSERT_NE(counted, std::string::npos) << text;
  ASSERT_NE(listed, std::string::npos) << text;
  EXPECT_LT(counted, listed);
  EXPECT_LT(listed, text.find("Settled contact parameters"));
  EXPECT_LT(text.find("early one"), text.find("late one"));
  const auto csv = testing::parse_csv(read_file(files.folder / "tables" / "advisories.csv"));
  ASSERT_EQ(csv.size(), 4u);  // header and three advisories
  EXPECT_EQ(csv[0][0], "stamp_s");
  testing::JsonChecker json(read_file(files.folder / "report.json"));
  EXPECT_NO_THROW(json.check());
  const std::string html = read_file(files.html);
  EXPECT_NE(html.find("<h2>Advisories</h2>"), std::string::npos);
  EXPECT_NE(html.find("rls-b fits badly"), std::string::npos);
}

TEST(AdvisoryReport, ARunWithoutAdvisoriesSaysSo) {
  const RunReport report = analyse(2);
  EXPECT_TRUE(report.advisory_tables.empty());
  EXPECT_NE(summary_text(report).find("no advisories"), std::string::npos);
  const grindid::test::ScratchDir out("advisory-report");
  ReportOptions options;
  options.plots.enabled = false;
  const WrittenFiles files = write_run_report(report, options, out.path());
  EXPECT_NE(read_file(files.text).find("no advisories"), std::string::npos);
  EXPECT_FALSE(fs::exists(files.folder / "tables" / "advisories.csv"));
}

}  // namespace
}  // namespace grindid::report
