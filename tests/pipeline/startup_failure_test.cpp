// Every executable refuses a bad start clearly: nonzero exit and a message naming the problem
// (for configs: file, line and key).
#include <fstream>

#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

class StartupFailure : public PipelineTest {
 protected:
  std::string write(const std::string& file, const std::string& text) {
    const auto path = scratch(file);
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(StartupFailure, LoggerNamesFileLineAndKeyOfABadConfig) {
  const auto config = write("bad_logger.yaml", "logger:\n  db: x.db\n  batch_rowz: 5\n");
  auto& logger = start("logger", "grindid-logger", {"--config", config}, 68);
  EXPECT_EQ(logger.wait_or_kill(30s), 1);
  EXPECT_NE(logger.log().find(config + ":3: logger.batch_rowz"), std::string::npos) << logger.log();
}

TEST_F(StartupFailure, LoggerRejectsABadValue) {
  const auto config = write("bad_value.yaml", "logger:\n  batch_interval_ms: -4\n");
  auto& logger = start("logger", "grindid-logger", {"--config", config}, 68);
  EXPECT_EQ(logger.wait_or_kill(30s), 1);
  EXPECT_NE(logger.log().find(config + ":2: logger.batch_interval_ms: must be > 0"),
            std::string::npos)
      << logger.log();
}

TEST_F(StartupFailure, LoggerFailsOnADatabaseItCannotOpen) {
  auto& logger = start("logger", "grindid-logger", {"--db", "/nonexistent/dir/x.db"}, 69);
  EXPECT_EQ(logger.wait_or_kill(30s), 1);
  EXPECT_NE(logger.log().find("/nonexistent/dir/x.db"), std::string::npos) << logger.log();
}

TEST_F(StartupFailure, LaunchNamesFileLineAndKeyOfABadLaunchFile) {
  const auto file = write("bad_launch.yaml",
                          "processes:\n  - name: a\n    executable: grindid-logger\n"
                          "    role: sauce\n");
  EXPECT_EQ(run_to_end("launch", "grindid-launch", {file}, 30s), 1);
  EXPECT_NE(processes_.back()->log().find(file + ":4: processes[0].role: unknown role 'sauce'"),
            std::string::npos)
      << processes_.back()->log();
}

TEST_F(StartupFailure, IdsLongerThanTheWireCarriesAreRefusedNamingTheirKey) {
  const std::string long_id(65, 'x');
  auto& acquisition =
      start("acquisition", "grindid-acquisition", {"--source", "sim", "--source-id", long_id}, 192);
  EXPECT_EQ(acquisition.wait_or_kill(30s), 1);
  EXPECT_NE(acquisition.log().find("service.source_id / --source-id: '" + long_id +
                                   "' is 65 characters, longer than the 64"),
            std::string::npos)
      << acquisition.log();
  auto& estimator = start("estimator", "grindid-estimator", {"--id", long_id}, 192);
  EXPECT_EQ(estimator.wait_or_kill(30s), 1);
  EXPECT_NE(estimator.log().find("estimator.id / --id: '" + long_id + "' is 65 characters"),
            std::string::npos)
      << estimator.log();
  // 64 is the bound, not an error: the id fits the wire exactly.
  auto& fits = start("acquisition-64", "grindid-acquisition",
                     {"--source", "sim", "--source-id", std::string(64, 'y'), "--wait-readers", "1",
                      "--wait-timeout", "0.2"},
                     192);
  EXPECT_NE(fits.wait_or_kill(30s), 0);  // nobody reads on the domain: the wait times out
  EXPECT_EQ(fits.log().find("characters, longer than"), std::string::npos) << fits.log();
  EXPECT_NE(fits.log().find("sample reader(s) matched within"), std::string::npos) << fits.log();
}

TEST_F(StartupFailure, SummaryFailsOnAMissingDatabase) {
  EXPECT_EQ(run_to_end("summary", "grindid-summary", {"--db", scratch("missing.db")}, 30s), 1);
  EXPECT_NE(processes_.back()->log().find("missing.db"), std::string::npos);
}

TEST_F(StartupFailure, EveryExecutableHasHelp) {
  for (const char* executable : {"grindid-logger", "grindid-launch", "grindid-summary"}) {
    EXPECT_EQ(run_to_end(executable, executable, {"--help"}, 30s), 0) << executable;
    const auto help = processes_.back()->log();
    EXPECT_NE(help.find("--config"), std::string::npos) << executable;
    EXPECT_NE(help.find("--log-level"), std::string::npos) << executable;
  }
  for (const char* executable : {"grindid-logger", "grindid-launch"}) {
    run_to_end(std::string(executable) + "-domain", executable, {"--help"}, 30s);
    EXPECT_NE(processes_.back()->log().find("--domain"), std::string::npos) << executable;
  }
  EXPECT_EQ(run_to_end("estimator-help", "grindid-estimator", {"--help"}, 30s), 0);
  const auto help = processes_.back()->log();
  EXPECT_NE(help.find("--checkpoint-dir"), std::string::npos) << help;
  EXPECT_NE(help.find("--checkpoint-period"), std::string::npos) << help;
}

}  // namespace
}  // namespace grindid::pipeline_test
