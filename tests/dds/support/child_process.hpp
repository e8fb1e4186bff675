// Starts an executable for a blackbox test, with its stdout/stderr captured in a file.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "grindid/process/process.hpp"

namespace grindid::test {

class ChildProcess {
 public:
  // argv[0] is the executable path; the log file is truncated. Throws process::SpawnError
  // (a std::runtime_error) when it cannot be started. The destructor SIGKILLs a child that is
  // still running.
  ChildProcess(std::vector<std::string> argv, std::string log_path);
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // True once the child exited within timeout.
  bool wait_for_exit(std::chrono::milliseconds timeout);
  bool running();
  void terminate();  // SIGTERM
  void kill();       // SIGKILL
  // Exit status (or 128 + signal) once exited, -1 before.
  int exit_code() const { return exit_code_; }
  // Whether the test had to SIGKILL the child (its shared memory then needs cleaning).
  bool killed() const { return child_.killed(); }
  std::string output() const;

 private:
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
