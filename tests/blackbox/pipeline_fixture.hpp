// Shared set-up of the blackbox tests: a scratch folder, the built executables, the test
// configs, processes that are killed and logged when a test fails, and the SHM clean-up.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "support/logged_process.hpp"

namespace grindid::pipeline_test {

using namespace std::chrono_literals;

// A service the fixture started; its log is appended to, so a name used again keeps both runs.
using Process = test::LoggedProcess;

class PipelineTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // Starts bin_dir/executable with args (+ --domain domain when domain >= 0); output goes to
  // <scratch>/<name>.log.
  Process& start(const std::string& name, const std::string& executable,
                 std::vector<std::string> args, int domain);

  // Starts as start() does, with standard input read from stdin_path (a file, or a FIFO the
  // test feeds).
  Process& start_with_stdin(const std::string& name, const std::string& stdin_path,
                            const std::string& executable, std::vector<std::string> args,
                            int domain);

  // The usual services of a run on a domain.
  Process& start_logger(int domain, const std::string& db, std::vector<std::string> extra = {});
  // Named after the config file's stem unless name is given (a second process of the same
  // estimator needs its own log).
  // The default waits for one estimate reader (the test's logger): a short stream at --speed 0
  // can be answered before the logger's reader is matched, and an exited estimator sends nothing.
  Process& start_estimator(int domain, const std::string& config_file,
                           std::vector<std::string> extra = {"--exit-when-finished",
                                                             "--wait-readers", "1"},
                           const std::string& name = "");
  // The simulated acquisition on a config (default: the pipeline suite's short_sim.yaml).
  Process& start_sim(int domain, int wait_readers, const std::string& speed = "0",
                     const std::string& config_path = test_config("short_sim.yaml"));

  // Runs a program to its end and returns its exit code (-1 on timeout).
  int run_to_end(const std::string& name, const std::string& executable,
                 std::vector<std::string> args, std::chrono::milliseconds timeout = 60s);

  // Writes the simulation of config_path as a contact CSV (grindid-offline --write-sim) into the
  // scratch folder, named after the config's stem; returns its path.
  std::string write_simulation_csv(const std::string& config_path);

  std::string scratch(const std::string& file) const { return (dir_ / file).string(); }
  static std::string test_config(const std::string& file);
  static std::string bin(const std::string& executable);

  // Polls the database (WAL: readable while the logger writes) until it holds at least samples
  // samples and answers answered samples (store::count_answered: estimates and the samples of
  // skip rows); false on timeout.
  static bool wait_for_recorded(const std::string& db_path, std::int64_t samples,
                                std::int64_t answers, std::chrono::milliseconds timeout);
  static bool wait_for_recorded_samples(const std::string& db_path, std::int64_t count,
                                        std::chrono::milliseconds timeout) {
    return wait_for_recorded(db_path, count, 0, timeout);
  }

  // Samples the short simulation publishes (computed by the simulator library itself).
  static std::uint64_t short_sim_samples();
  // The same for the simulation: of any config file.
  static std::uint64_t simulated_samples(const std::string& config_path);

  std::filesystem::path dir_;
  std::vector<std::unique_ptr<Process>> processes_;
};

// Text between "prefix" and the next non-digit in text, as a number (-1 when absent).
long long number_after(const std::string& text, const std::string& prefix);

}  // namespace grindid::pipeline_test
