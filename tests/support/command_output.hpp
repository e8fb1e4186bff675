// Runs a shell command for a test and keeps what it printed: for the command-line tools' tests,
// which check exit codes and messages. Spawned by grindid::process (the tests' and the
// services' one way to start a program), its output through a private temporary file.
#pragma once

#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "grindid/process/process.hpp"

namespace grindid::test {

struct CommandResult {
  int exit_code =
      -1;  // -1: not started, killed by a signal, or still running at the timeout (then killed)
  std::string output;  // stdout and stderr, interleaved as printed
};

inline CommandResult run_command(const std::string& command,
                                 std::chrono::milliseconds timeout = std::chrono::seconds(120)) {
  CommandResult result;
  std::string output_path =
      (std::filesystem::temp_directory_path() / "grindid-command-XXXXXX").string();
  const int fd = ::mkstemp(output_path.data());
  if (fd < 0) return result;
  ::close(fd);
  try {
    process::SpawnOptions options;
    options.output = process::Output::kFile;
    options.output_file = output_path;
    process::Process child({"/bin/sh", "-c", command}, options);
    const auto status = child.wait(timeout);
    if (status && !status->signaled) result.exit_code = status->code;
  } catch (const process::SpawnError&) {
    // exit_code stays -1: the test fails on it, with the message it checks for missing.
  }
  std::ifstream in(output_path);
  std::ostringstream text;
  text << in.rdbuf();
  result.output = text.str();
  ::unlink(output_path.c_str());
  return result;
}

}  // namespace grindid::test
