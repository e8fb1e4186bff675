// A service started by a blackbox test: output to a log file, stopped by signal, reaped with a
// timeout so a hanging service fails the test instead of blocking it.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "grindid/process/process.hpp"

namespace grindid::pipeline_test {

class Process {
 public:
  // Starts argv (argv[0] a path) with stdout and stderr appended to log_path. Throws
  // process::SpawnError when it cannot be started. The destructor SIGKILLs and reaps a process
  // still running.
  Process(std::string name, std::vector<std::string> argv, std::string log_path);
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  void send(int signal);
  bool running();
  // Exit code, or 128 + signal; std::nullopt if still running after timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  // Waits; on timeout SIGKILLs, reaps and returns -1.
  int wait_or_kill(std::chrono::milliseconds timeout);
  // Waits until the log contains text (true) or the timeout passes / the process exits.
  bool wait_for_log(const std::string& text, std::chrono::milliseconds timeout);

  const std::string& name() const { return name_; }
  std::string log() const;
  std::string command() const;

 private:
  std::string name_;
  std::string log_path_;
  process::Process child_;
};

}  // namespace grindid::pipeline_test
