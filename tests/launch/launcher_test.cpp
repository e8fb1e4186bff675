#include "launcher.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/scratch_dir.hpp"

namespace grindid::launch {
namespace {

using std::chrono::milliseconds;

// A scratch folder; children append lines to its events file so the test sees their order.
class LauncherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = grindid::test::make_scratch_dir("launch");
    events_ = (dir_ / "events").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  ProcessSpec shell(const std::string& name, Role role, const std::string& script) {
    ProcessSpec process;
    process.name = name;
    process.executable = "sh";
    process.args = {"-c", script, "sh"};
    process.role = role;
    process.pass_domain = false;
    return process;
  }
  // Appends word to the events file.
  std::string note(const std::string& word) { return "echo " + word + " >> " + events_; }
  // A recorder: notes "recorder-stopped" when it gets SIGTERM, then exits 0.
  ProcessSpec recorder() {
    return shell("recorder", Role::kRecorder,
                 "trap '" + note("recorder-stopped") + "; exit 0' TERM; " + note("recorder-up") +
                     "; while true; do sleep 0.02; done");
  }
  std::vector<std::string> events() {
    std::ifstream in(events_);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  int run(LaunchSpec spec, std::optional<int> domain = std::nullopt) {
    LauncherOptions options;
    options.bin_dir = "/nonexistent";  // sh comes from PATH
    options.domain_id = domain;
    Launcher launcher(std::move(spec), options);
    return launcher.run();
  }

  std::filesystem::path dir_;
  std::string events_;
};

TEST_F(LauncherTest, EndsInOrderSourceThenWorkersThenRecorder) {
  LaunchSpec spec;
  spec.processes.push_back(recorder());
  spec.processes.back().start_delay = milliseconds(0);
  spec.processes.push_back(shell("worker", Role::kWorker, "sleep 0.4; " + note("worker-done")));
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.1; " + note("source-done")));
  spec.processes.back().start_delay = milliseconds(100);  // the recorder is up first
  spec.after.push_back(shell("summary", Role::kWorker, note("after")));
  EXPECT_EQ(run(spec), 0);
  EXPECT_EQ(events(), (std::vector<std::string>{"recorder-up", "source-done", "worker-done",
                                                "recorder-stopped", "after"}));
}

TEST_F(LauncherTest, AServiceIsStoppedAfterTheWorkersAndBeforeTheRecorder) {
  LaunchSpec spec;
  spec.processes.push_back(recorder());
  spec.processes.push_back(shell("service", Role::kService,
                                 "trap '" + note("service-stopped") + "; exit 0' TERM; " +
                                     note("service-up") + "; while true; do sleep 0.02; done"));
  spec.processes.push_back(shell("worker", Role::kWorker, "sleep 0.4; " + note("worker-done")));
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.1; " + note("source-done")));
  spec.processes.back().start_delay = milliseconds(100);  // the recorder and service are up
  EXPECT_EQ(run(spec), 0);
  EXPECT_EQ(events(),
            (std::vector<std::string>{"recorder-up", "service-up", "source-done", "worker-done",
                                      "service-stopped", "recorder-stopped"}));
}

TEST_F(LauncherTest, AFailingServiceIsReportedAndTheCellRunsOn) {
  LaunchSpec spec;
  spec.processes.push_back(recorder());
  spec.processes.push_back(shell("service", Role::kService, "exit 2"));
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.3; " + note("source-done")));
  EXPECT_EQ(run(spec), 1);
  EXPECT_EQ(events(), (std::vector<std::string>{"recorder-up", "source-done", "recorder-stopped"}));
}

TEST_F(LauncherTest, AFailingSourceFailsTheRunButTheRecorderStillStopsCleanly) {
  LaunchSpec spec;
  spec.processes.push_back(recorder());
  spec.processes.push_back(shell("worker", Role::kWorker, "sleep 30"));
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.2; exit 3"));
  spec.after.push_back(shell("summary", Role::kWorker, note("after")));
  const auto started = std::chrono::steady_clock::now();
  EXPECT_EQ(run(spec), 1);
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5));
  const auto seen = events();
  EXPECT_EQ(seen, (std::vector<std::string>{"recorder-up", "recorder-stopped"}));  // no "after"
}

TEST_F(LauncherTest, AWorkerThatDoesNotFinishIsStoppedAndFailsTheRun) {
  LaunchSpec spec;
  spec.finish_timeout = milliseconds(300);
  spec.processes.push_back(recorder());
  spec.processes.push_back(shell("worker", Role::kWorker, "sleep 30"));
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.1"));
  EXPECT_EQ(run(spec), 1);
  EXPECT_EQ(events().back(), "recorder-stopped");
}

TEST_F(LauncherTest, KillsWhatIgnoresSigterm) {
  LaunchSpec spec;
  spec.stop_timeout = milliseconds(300);
  spec.processes.push_back(
      shell("stubborn", Role::kRecorder,
            "trap '' TERM; " + note("up") + "; while true; do sleep 0.02; done"));
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.2"));
  const auto started = std::chrono::steady_clock::now();
  EXPECT_EQ(run(spec), 1);  // killed by SIGKILL: a failure
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5));
}

TEST_F(LauncherTest, ARecorderThatEndsEarlyFailsTheRun) {
  LaunchSpec spec;
  spec.processes.push_back(shell("recorder", Role::kRecorder, "exit 0"));
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.5"));
  EXPECT_EQ(run(spec), 1);
}

TEST_F(LauncherTest, StopEndsEverythingAndReportsTheInterruption) {
  LaunchSpec spec;
  spec.processes.push_back(recorder());
  spec.processes.push_back(
      shell("source", Role::kSource,
            "trap '" + note("source-stopped") + "; exit 0' TERM; while true; do sleep 0.02; done"));
  LauncherOptions options;
  options.bin_dir = "/nonexistent";
  Launcher launcher(spec, options);
  std::thread stopper([&] {
    std::this_thread::sleep_for(milliseconds(300));
    launcher.stop();
  });
  EXPECT_EQ(launcher.run(), 130);
  stopper.join();
  const auto seen = events();
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[1], "source-stopped");  // sources and workers before the recorder
  EXPECT_EQ(seen[2], "recorder-stopped");
}

TEST_F(LauncherTest, PassesTheDomainToChildrenThatWantIt) {
  LaunchSpec spec;
  auto source = shell("source", Role::kSource, "echo \"$@\" >> " + events_);
  source.args.push_back("--flag");
  source.pass_domain = true;
  spec.processes.push_back(source);
  auto other = shell("other", Role::kWorker, "echo \"other $@\" >> " + events_);
  spec.processes.push_back(other);  // pass_domain false
  EXPECT_EQ(run(spec, 61), 0);
  auto seen = events();
  std::sort(seen.begin(), seen.end());  // both run at once: either may write first
  EXPECT_EQ(seen, (std::vector<std::string>{"--flag --domain 61", "other "}));
}

TEST_F(LauncherTest, PrefixesEachOutputLineWithTheProcessName) {
  LaunchSpec spec;
  spec.processes.push_back(shell("src", Role::kSource, "echo one; echo two >&2; printf tail"));
  spec.processes.push_back(shell("longname", Role::kWorker, "echo three"));
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int code = run(spec);
  const auto out = ::testing::internal::GetCapturedStdout();
  const auto err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 0);
  EXPECT_NE(out.find("src      | one\n"), std::string::npos) << out;
  EXPECT_NE(out.find("src      | tail\n"), std::string::npos) << out;
  EXPECT_NE(out.find("longname | three\n"), std::string::npos) << out;
  EXPECT_NE(err.find("src      | two\n"), std::string::npos) << err;
}

TEST_F(LauncherTest, RefusesToStartWithAMissingExecutable) {
  LaunchSpec spec;
  spec.processes.push_back(shell("source", Role::kSource, note("ran")));
  ProcessSpec ghost;
  ghost.name = "ghost";
  ghost.executable = "grindid-no-such-program";
  spec.processes.push_back(ghost);
  LauncherOptions options;
  options.bin_dir = "/nonexistent";
  EXPECT_THROW(Launcher(spec, options), std::runtime_error);
  EXPECT_TRUE(events().empty());  // nothing was started
}

RestartSpec on_failure(int limit, milliseconds backoff = milliseconds(50)) {
  RestartSpec restart;
  restart.policy = RestartPolicy::kOnFailure;
  restart.limit = limit;
  restart.backoff = backoff;
  return restart;
}

std::size_t count(const std::vector<std::string>& lines, const std::string& word) {
  return static_cast<std::size_t>(std::count(lines.begin(), lines.end(), word));
}

TEST(RestartDelay, DoublesFromTheBackoffUpToAMinute) {
  const auto spec = on_failure(10, milliseconds(500));
  EXPECT_EQ(restart_delay(spec, 1), milliseconds(500));
  EXPECT_EQ(restart_delay(spec, 2), milliseconds(1000));
  EXPECT_EQ(restart_delay(spec, 3), milliseconds(2000));
  EXPECT_EQ(restart_delay(spec, 20), milliseconds(60000));
}

TEST_F(LauncherTest, AFailingWorkerIsRestartedUpToItsLimitWhileTheCellRunsOn) {
  LaunchSpec spec;
  spec.processes.push_back(recorder());
  auto worker = shell("worker", Role::kWorker, note("worker-run") + "; exit 3");
  worker.restart = on_failure(2);
  spec.processes.push_back(worker);
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.8; " + note("source-done")));
  spec.after.push_back(shell("summary", Role::kWorker, note("after")));
  ::testing::internal::CaptureStdout();
  const auto started = std::chrono::steady_clock::now();
  const int code = run(spec);
  const auto took = std::chrono::steady_clock::now() - started;
  const auto log = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, 1);  // it gave up on the worker: the exit code says so
  const auto seen = events();
  EXPECT_EQ(count(seen, "worker-run"), 3u) << log;  // the first run and two restarts
  EXPECT_EQ(count(seen, "source-done"), 1u);        // the cell was not stopped
  EXPECT_EQ(seen.back(), "after");                  // and ended in order
  EXPECT_GE(took, milliseconds(50 + 100));          // the back-offs were waited for
  EXPECT_NE(log.find("worker failed (exit 3): restart 1 of 2 in 0.1 s"), std::string::npos) << log;
  EXPECT_NE(log.find("restart 2 of 2"), std::string::npos) << log;
  EXPECT_NE(log.find("giving up"), std::string::npos) << log;
}

TEST_F(LauncherTest, AWorkerThatRecoversAfterARestartLeavesASuccessfulRun) {
  LaunchSpec spec;
  spec.processes.push_back(recorder());
  const std::string marker = (dir_ / "crashed-once").string();
  auto worker = shell("worker", Role::kWorker,
                      "if [ -f " + marker + " ]; then sleep 0.3; " + note("worker-done") +
                          "; else touch " + marker + "; exit 4; fi");
  worker.restart = on_failure(3);
  spec.processes.push_back(worker);
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.1; " + note("source-done")));
  EXPECT_EQ(run(spec), 0);
  const auto seen = events();
  EXPECT_EQ(count(seen, "worker-done"), 1u);
  EXPECT_EQ(seen.back(), "recorder-stopped");
}

TEST_F(LauncherTest, WithRestartNoAFailedWorkerIsReportedAndTheOthersRunOn) {
  LaunchSpec spec;
  spec.processes.push_back(recorder());
  spec.processes.push_back(shell("crasher", Role::kWorker, "exit 3"));  // restart: no (default)
  spec.processes.push_back(shell("steady", Role::kWorker, "sleep 0.5; " + note("steady-done")));
  spec.processes.push_back(shell("source", Role::kSource, "sleep 0.3; " + note("source-done")));
  EXPECT_EQ(run(spec), 1);
  auto seen = events();
  EXPECT_EQ(seen, (std::vector<std::string>{"recorder-up", "source-done", "steady-done",
                                            "recorder-stopped"}));
}

TEST_F(LauncherTest, ASourceThatFailsForGoodStillStopsTheCell) {
  LaunchSpec spec;
  spec.processes.push_back(recorder());
  spec.processes.push_back(shell("worker", Role::kWorker, "sleep 30"));
  auto source = shell("source", Role::kSource, note("source-run") + "; exit 2");
  source.restart = on_failure(1, milliseconds(20));
  spec.processes.push_back(source);
  const auto started = std::chrono::steady_clock::now();
  EXPECT_EQ(run(spec), 1);
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5));
  const auto seen = events();
  EXPECT_EQ(count(seen, "source-run"), 2u);
  EXPECT_EQ(seen.back(), "recorder-stopped");
}

}  // namespace
}  // namespace grindid::launch
