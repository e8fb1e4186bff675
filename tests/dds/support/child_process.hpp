// Starts an executable for a blackbox test, with its stdout/stderr captured in a file.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace grindid::test {

class ChildProcess {
 public:
  // argv[0] is the executable path. Throws std::runtime_error when fork/exec fails.
  ChildProcess(std::vector<std::string> argv, std::string log_path);
  // Kills (SIGKILL) a child that is still running.
  ~ChildProcess();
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
  bool killed() const { return killed_; }
  std::string output() const;

 private:
  void reap(int status);

  std::string log_path_;
  pid_t pid_ = -1;
  int exit_code_ = -1;
  bool killed_ = false;
};

// Runs to completion (killed after timeout); returns the exit code and fills output.
int run_to_exit(const std::vector<std::string>& argv, const std::string& log_path,
                std::chrono::milliseconds timeout, std::string& output);

// Removes the shared-memory segments left by killed Fast DDS processes (`fastdds shm clean`).
void clean_fastdds_shm();

}  // namespace grindid::test
