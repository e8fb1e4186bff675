// grindid-report as a program: --summary prints the Table-2 comparison and writes nothing;
// bad arguments fail with a clear message.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/command_output.hpp"
#include "support/scratch_dir.hpp"
#include "test_database.hpp"

namespace grindid::report {
namespace {

namespace fs = std::filesystem;

using grindid::test::CommandResult;

// Runs a shell command in folder.
CommandResult run_in(const fs::path& folder, const std::string& command) {
  return grindid::test::run_command("cd '" + folder.string() + "' && " + command);
}

class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = grindid::test::make_scratch_dir("report-cli");
    fs::create_directories(folder_ / "cwd");
    db_ = testing::cached_database("cli", [](const std::string& path) {
      testing::TestDatabase db(path);
      testing::fill_synthetic_run(db, db.add_run("2024-03-01T00:00:00Z"), {});
    });
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(folder_, ignored);
  }
  static std::string exe() { return std::string("'") + GRINDID_REPORT_EXE + "'"; }
  static inline fs::path folder_;
  static inline std::string db_;
};

TEST_F(ReportCli, SummaryPrintsTable2NextToTruthAndWritesNoFiles) {
  const CommandResult r = run_in(folder_ / "cwd", exe() + " --summary --db '" + db_ + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string expected : {"P (W)", "b ukf-a", "b rls-b", "b truth", "h truth", "500",
                                     "3000", "Verdicts", "steadier: ukf-a", "Largest |error|"}) {
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
  }
  EXPECT_TRUE(fs::is_empty(folder_ / "cwd"));
}

TEST_F(ReportCli, FullReportListsItsFiles) {
  const fs::path out = folder_ / "out";
  const CommandResult r = run_in(folder_, exe() + " --db '" + db_ + "' --out '" + out.string() +
                                              "' --config '" + GRINDID_REPORT_CONFIG + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "index.html"));
  EXPECT_TRUE(fs::exists(out / "run-1" / "report.html"));
  EXPECT_TRUE(fs::exists(out / "run-1" / "tables" / "sim-7_table2.csv"));
  EXPECT_NE(r.output.find("report.html"), std::string::npos) << r.output;
}

TEST_F(ReportCli, BadArgumentsFailClearly) {
  CommandResult r = run_in(folder_, exe() + " --db missing.db --out x");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no such database"), std::string::npos) << r.output;
  r = run_in(folder_, exe() + " --db '" + db_ + "' --run 42 --summary");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no run 42"), std::string::npos) << r.output;
  r = run_in(folder_, exe() + " --db '" + db_ + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
}

TEST_F(ReportCli, ConfigErrorsNameFileLineAndKey) {
  const fs::path config = folder_ / "bad.yaml";
  {
    std::FILE* f = std::fopen(config.c_str(), "w");
    std::fputs("settled_fraction: 0.2\nsettling_bnad: 0.05\n", f);
    std::fclose(f);
  }
  const CommandResult r =
      run_in(folder_, exe() + " --summary --db '" + db_ + "' --config '" + config.string() + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.yaml:2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("settling_bnad"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace grindid::report
