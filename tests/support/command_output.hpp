// Runs a shell command for a test and keeps what it printed: for the command-line tools' tests,
// which check exit codes and messages.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace grindid::test {

struct CommandResult {
  int exit_code = -1;  // -1: the shell could not be started, or the command died of a signal
  std::string output;  // stdout and stderr, interleaved as printed
};

inline CommandResult run_command(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace grindid::test
