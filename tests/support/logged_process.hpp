// A program started by a test, the tests' one wrapper of grindid::process::Process (the blackbox,
// dds and acquisition suites): stdout and stderr into a log file, signalled, waited for with a
// timeout so a hanging program fails the test instead of blocking it. The destructor SIGKILLs
// and reaps a program still running.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "grindid/process/process.hpp"

namespace grindid::test {

class LoggedProcess {
 public:
  enum class Log { kTruncate, kAppend };

  // Starts argv (argv[0] a path) with its output in log_path. Throws process::SpawnError (a
  // std::runtime_error) when it cannot be started. name only labels it in the tests' messages.
  LoggedProcess(std::vector<std::string> argv, std::string log_path, Log log = Log::kTruncate,
                std::string name = "");
  LoggedProcess(const LoggedProcess&) = delete;
  LoggedProcess& operator=(const LoggedProcess&) = delete;

  void send(int signal);
  bool running();
  // Exit code, or 128 + signal; std::nullopt if still running after timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  // Waits; on timeout SIGKILLs, reaps and returns -1.
  int wait_or_kill(std::chrono::milliseconds timeout);
  // SIGKILL and reap.
  void kill();
  // Whether the test had to SIGKILL it (its shared memory then needs cleaning).
  bool killed() const { return child_.killed(); }
  // Exit code (or 128 + signal) once it was seen to exit, -1 before.
  int exit_code() const { return exit_code_; }
  // Waits until the log contains text (true) or the timeout passes / the process exits.
  bool wait_for_log(const std::string& text, std::chrono::milliseconds timeout);

  const std::string& name() const { return name_; }
  std::string log() const;
  std::string command() const;

 private:
  std::string name_;
  std::string log_path_;
  process::Process child_;
  int exit_code_ = -1;
};

// Runs to completion (killed after timeout); returns the exit code and fills output.
int run_to_exit(const std::vector<std::string>& argv, const std::string& log_path,
                std::chrono::milliseconds timeout, std::string& output);

// Removes the shared-memory segments left by killed Fast DDS processes (`fastdds shm clean`).
void clean_fastdds_shm();

}  // namespace grindid::test
