#include "child_process.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "executable_path.hpp"

namespace grindid::launch {
namespace {

ExitStatus wait_for_exit(ChildProcess& child) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (child.running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_FALSE(child.running());
  return child.poll().value_or(ExitStatus{-1, 0, false});
}

std::string read_all(int fd) {
  std::string text;
  char buffer[256];
  ssize_t got;
  while ((got = read(fd, buffer, sizeof buffer)) > 0) text.append(buffer, got);
  return text;
}

TEST(ChildProcess, ReportsTheExitCode) {
  ChildProcess child({"sh", "-c", "exit 3"});
  const auto status = wait_for_exit(child);
  EXPECT_FALSE(status.signaled);
  EXPECT_EQ(status.code, 3);
  EXPECT_FALSE(status.success());
  EXPECT_EQ(status.describe(), "exit 3");
}

TEST(ChildProcess, CapturesStdoutAndStderrSeparately) {
  ChildProcess child({"sh", "-c", "echo out; echo err >&2"});
  EXPECT_EQ(read_all(child.stdout_fd()), "out\n");
  EXPECT_EQ(read_all(child.stderr_fd()), "err\n");
  EXPECT_TRUE(wait_for_exit(child).success());
}

TEST(ChildProcess, ReportsTheSignalThatEndedIt) {
  ChildProcess child({"sleep", "10"});
  child.send(SIGTERM);
  const auto status = wait_for_exit(child);
  EXPECT_TRUE(status.signaled);
  EXPECT_EQ(status.signal, SIGTERM);
  EXPECT_EQ(status.describe(), "killed by SIGTERM");
}

TEST(ChildProcess, RunsInItsOwnProcessGroup) {
  ChildProcess child({"sleep", "10"});
  EXPECT_EQ(getpgid(child.pid()), child.pid());
  child.send(SIGKILL);
  wait_for_exit(child);
}

TEST(ChildProcess, ThrowsWhenTheProgramCannotStart) {
  try {
    ChildProcess child({"/nonexistent/grindid-nothing"});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("grindid-nothing"), std::string::npos);
  }
}

TEST(ResolveExecutable, FindsNamesInTheBinDirThenInPath) {
  const auto from_path = resolve_executable("sh", "/nonexistent");
  EXPECT_EQ(from_path.substr(from_path.size() - 3), "/sh");
  EXPECT_EQ(access(from_path.c_str(), X_OK), 0);
  EXPECT_EQ(resolve_executable("sh", "/bin"), "/bin/sh");
  EXPECT_EQ(resolve_executable("/bin/sh", "/nonexistent"), "/bin/sh");
  EXPECT_THROW(resolve_executable("grindid-no-such-program", "/bin"), std::runtime_error);
  EXPECT_THROW(resolve_executable("/nonexistent/sh", "/bin"), std::runtime_error);
  EXPECT_FALSE(own_bin_dir().empty());
}

}  // namespace
}  // namespace grindid::launch
