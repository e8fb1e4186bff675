#include "grindid/process/process.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>

#include "support/scratch_dir.hpp"

namespace grindid::process {
namespace {

using std::chrono::milliseconds;

std::string read_all(int fd) {
  std::string text;
  char buffer[256];
  ssize_t got;
  while ((got = read(fd, buffer, sizeof buffer)) > 0) text.append(buffer, got);
  return text;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

ExitStatus finish(Process& child) {
  const auto status = child.wait(std::chrono::seconds(10));
  EXPECT_TRUE(status.has_value());
  return status.value_or(ExitStatus{-1, 0, false});
}

TEST(Process, ReportsTheExitCode) {
  Process child({"sh", "-c", "exit 3"});
  const auto status = finish(child);
  EXPECT_FALSE(status.signaled);
  EXPECT_EQ(status.code, 3);
  EXPECT_FALSE(status.success());
  EXPECT_EQ(status.shell_code(), 3);
  EXPECT_EQ(status.describe(), "exit 3");
}

TEST(Process, CapturesStdoutAndStderrSeparatelyOnPipes) {
  SpawnOptions options;
  options.output = Output::kPipes;
  Process child({"sh", "-c", "echo out; echo err >&2"}, options);
  EXPECT_EQ(read_all(child.stdout_fd()), "out\n");
  EXPECT_EQ(read_all(child.stderr_fd()), "err\n");
  EXPECT_TRUE(finish(child).success());
}

TEST(Process, WritesBothStreamsIntoAFileTruncatedOrAppended) {
  const grindid::test::ScratchDir dir("process");
  SpawnOptions options;
  options.output = Output::kFile;
  options.output_file = dir.file("out.log");
  {
    Process first({"sh", "-c", "echo one; echo two >&2"}, options);
    EXPECT_TRUE(finish(first).success());
  }
  EXPECT_EQ(file_text(options.output_file), "one\ntwo\n");
  options.append = true;
  {
    Process second({"sh", "-c", "echo three"}, options);
    EXPECT_TRUE(finish(second).success());
  }
  EXPECT_EQ(file_text(options.output_file), "one\ntwo\nthree\n");
  options.append = false;
  {
    Process third({"sh", "-c", "echo four"}, options);
    EXPECT_TRUE(finish(third).success());
  }
  EXPECT_EQ(file_text(options.output_file), "four\n");
}

TEST(Process, AddsToTheEnvironment) {
  const grindid::test::ScratchDir dir("process");
  SpawnOptions options;
  options.output = Output::kFile;
  options.output_file = dir.file("env.log");
  options.environment = {{"GRINDID_TEST_VALUE", "42"}, {"HOME", "/elsewhere"}};
  Process child({"sh", "-c", "echo \"$GRINDID_TEST_VALUE $HOME ${PATH:+has-path}\""}, options);
  EXPECT_TRUE(finish(child).success());
  EXPECT_EQ(file_text(options.output_file), "42 /elsewhere has-path\n");
}

TEST(Process, ReportsTheSignalThatEndedIt) {
  Process child({"sleep", "10"});
  child.send(SIGTERM);
  const auto status = finish(child);
  EXPECT_TRUE(status.signaled);
  EXPECT_EQ(status.signal, SIGTERM);
  EXPECT_EQ(status.shell_code(), 128 + SIGTERM);
  EXPECT_EQ(status.describe(), "killed by SIGTERM");
}

TEST(Process, WaitTimesOutWhileItRuns) {
  Process child({"sleep", "10"});
  EXPECT_FALSE(child.wait(milliseconds(50)).has_value());
  EXPECT_TRUE(child.running());
  EXPECT_TRUE(child.kill().signaled);
  EXPECT_TRUE(child.killed());
  EXPECT_FALSE(child.running());
}

TEST(Process, TerminateSendsSigtermThenSigkillAfterTheGrace) {
  Process polite({"sleep", "10"});
  const auto stopped = polite.terminate(milliseconds(2000));
  EXPECT_EQ(stopped.signal, SIGTERM);
  EXPECT_FALSE(polite.killed());

  // Ignores SIGTERM (and says when it is ready, so the trap is in place before the signal).
  SpawnOptions options;
  options.output = Output::kPipes;
  Process stubborn({"sh", "-c", "trap '' TERM; echo ready; while true; do sleep 0.02; done"},
                   options);
  char c;
  ASSERT_EQ(read(stubborn.stdout_fd(), &c, 1), 1);
  const auto started = std::chrono::steady_clock::now();
  const auto killed = stubborn.terminate(milliseconds(200));
  EXPECT_GE(std::chrono::steady_clock::now() - started, milliseconds(200));
  EXPECT_EQ(killed.signal, SIGKILL);
  EXPECT_TRUE(stubborn.killed());
}

TEST(Process, CanRunInItsOwnProcessGroup) {
  SpawnOptions options;
  options.own_process_group = true;
  Process grouped({"sleep", "10"}, options);
  EXPECT_EQ(getpgid(grouped.pid()), grouped.pid());
  Process plain({"sleep", "10"});
  EXPECT_EQ(getpgid(plain.pid()), getpgrp());
}

TEST(Process, ThrowsWhenTheProgramCannotStart) {
  try {
    Process child({"/nonexistent/grindid-nothing"});
    FAIL() << "expected an exception";
  } catch (const SpawnError& error) {
    EXPECT_NE(std::string(error.what()).find("grindid-nothing"), std::string::npos);
  }
  SpawnOptions options;
  options.output = Output::kFile;
  options.output_file = "/nonexistent/dir/out.log";
  EXPECT_THROW(Process({"sh", "-c", "true"}, options), SpawnError);
}

TEST(Process, TheDestructorKillsARunningChild) {
  pid_t pid = 0;
  {
    Process child({"sleep", "10"});
    pid = child.pid();
  }
  EXPECT_NE(::kill(pid, 0), 0);  // reaped: the pid is gone
}

}  // namespace
}  // namespace grindid::process
