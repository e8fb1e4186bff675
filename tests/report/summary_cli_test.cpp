// grindid-summary refuses a settled value from an incomplete or update-less segment: it prints
// why in the cell and exits 3, unless --allow-incomplete.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "test_database.hpp"

namespace grindid::report {
namespace {

struct Result {
  int exit_code = -1;
  std::string output;
};

Result run(const std::string& arguments) {
  Result r;
  const std::string command = std::string("'") + GRINDID_SUMMARY_EXE + "' " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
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
  const Result r = run("--db '" + path + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("incomplete"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ukf-a"), std::string::npos) << r.output;
}

TEST(SummaryCli, IncompleteAndUpdatelessSegmentsAreMarkedAndExitThree) {
  const Result r = run("--db '" + unsettled_db() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("rls-b segment 1: incomplete"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ukf-a segment 2: no updates"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--allow-incomplete"), std::string::npos) << r.output;
}

TEST(SummaryCli, AllowIncompleteExitsZeroButStillMarksThem) {
  const Result r = run("--allow-incomplete --db '" + unsettled_db() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("incomplete"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no updates"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace grindid::report
