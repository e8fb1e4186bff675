// grindid-summary refuses a settled value from an incomplete or update-less segment: it prints
// why in the cell and exits 3, unless --allow-incomplete.
#include <gtest/gtest.h>

#include <string>

#include "support/command_output.hpp"
#include "test_database.hpp"

namespace grindid::report {
namespace {

using grindid::test::CommandResult;

CommandResult run(const std::string& arguments) {
  return grindid::test::run_command(std::string("'") + GRINDID_SUMMARY_EXE + "' " + arguments);
}

std::string unsettled_db() {
  return testing::cached_database("summary-unsettled", [](const std::string& path) {
    testing::TestDatabase db(path);
    testing::fill_run_with_unsettled_segments(db, db.add_run("2024-05-01T00:00:00Z"));
  });
}

TEST(SummaryCli, ACompleteRunExitsZero) {
  const std::string path = testing::cached_database("summary-complete", [](const std::string& p) {
    testing::TestDatabase db(p);
    testing::fill_synthetic_run(db, db.add_run("2024-05-01T00:00:00Z"), {});
  });
  const CommandResult r = run("--db '" + path + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("incomplete"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ukf-a"), std::string::npos) << r.output;
  // A file from before the advisories table: none.
  EXPECT_NE(r.output.find("no advisories\n"), std::string::npos) << r.output;
}

TEST(SummaryCli, PrintsOneLinePerAdvisoryCodeWithItsCount) {
  const std::string path = testing::cached_database("summary-advisories", [](const std::string& p) {
    testing::TestDatabase db(p);
    testing::SyntheticRun run;
    run.levels = {{2500, 2.0e4, 300.0}};
    testing::fill_synthetic_run(db, db.add_run("2024-05-01T00:00:00Z"), run);
    testing::add_advisories_table(db);
    db.exec(R"(
INSERT INTO advisories(run_id, source_id, estimator_id, stamp_s, severity, code) VALUES
  (1, 'sim-7', '', 1.5, 'warning', 'power_above_limit'),
  (1, 'sim-7', '', 4.5, 'warning', 'power_above_limit'),
  (1, 'sim-7', 'rls-b', 3.0, 'alarm', 'estimator_silent');
)");
  });
  const CommandResult r = run("--db '" + path + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("advisories:\n  estimator_silent: 1 (1 alarm)\n"
                          "  power_above_limit: 2 (2 warning)\n"),
            std::string::npos)
      << r.output;
  const CommandResult other = run("--source other --db '" + path + "'");
  EXPECT_NE(other.output.find("no advisories"), std::string::npos) << other.output;
}

TEST(SummaryCli, IncompleteAndUpdatelessSegmentsAreMarkedAndExitThree) {
  const CommandResult r = run("--db '" + unsettled_db() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("rls-b segment 1: incomplete"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ukf-a segment 2: no updates"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--allow-incomplete"), std::string::npos) << r.output;
}

TEST(SummaryCli, AllowIncompleteExitsZeroButStillMarksThem) {
  const CommandResult r = run("--allow-incomplete --db '" + unsettled_db() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("incomplete"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no updates"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace grindid::report
