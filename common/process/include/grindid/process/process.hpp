// One child process: started with an argv, its output inherited, on pipes, in a file or
// discarded, an environment with additions; signalled, polled, waited for with a timeout, and
// terminated (SIGTERM, then SIGKILL after a grace period). The destructor kills and reaps a
// child that is still running, so no test or tool leaves one behind.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "grindid/process/exit_status.hpp"

namespace grindid::process {

// The program could not be started (not found, not executable, fork failed, ...).
class SpawnError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Output {
  kInherit,  // the parent's stdout and stderr
  kPipes,    // one pipe each, read through stdout_fd() / stderr_fd()
  kFile,     // both into output_file
  kDiscard,  // /dev/null
};

struct SpawnOptions {
  Output output = Output::kInherit;
  std::string output_file;  // kFile: stdout and stderr together
  bool append = false;      // kFile: append instead of truncating
  // Set (or replaced) in the child's environment; the rest is the parent's.
  std::map<std::string, std::string> environment;
  // Its own process group: a terminal's Ctrl-C then reaches only the parent, which stops its
  // children itself, in order.
  bool own_process_group = false;
  // SIGTERM to the child when the parent dies (Linux), so nothing outlives a crashed parent.
  bool terminate_with_parent = false;
};

class Process {
 public:
  // Starts argv[0] (a path, or a name looked up in PATH) with argv; stdin is /dev/null, the
  // signal mask and the dispositions of SIGINT, SIGTERM and SIGPIPE are reset to the defaults.
  // Throws SpawnError naming the program when it cannot be started.
  explicit Process(const std::vector<std::string>& argv, const SpawnOptions& options = {});
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  const std::vector<std::string>& argv() const { return argv_; }

  // Output::kPipes: read ends of the child's stdout and stderr; -1 once closed (or otherwise).
  int stdout_fd() const { return stdout_fd_; }
  int stderr_fd() const { return stderr_fd_; }
  void close_stdout();
  void close_stderr();

  // Sends a signal to the child (no-op once it has exited).
  void send(int signal);
  // Reaps the child if it has exited (never blocks); its status once it has.
  const std::optional<ExitStatus>& poll();
  bool running() { return !poll().has_value(); }
  // Waits up to timeout; the status, or std::nullopt if it is still running.
  std::optional<ExitStatus> wait(std::chrono::milliseconds timeout);
  // Waits as long as it takes.
  ExitStatus wait();
  // SIGTERM, then SIGKILL if it is still running after grace; reaps it and returns its status.
  ExitStatus terminate(std::chrono::milliseconds grace);
  // SIGKILL and reap.
  ExitStatus kill();
  // Whether kill() or terminate() had to send SIGKILL.
  bool killed() const { return killed_; }

 private:
  std::vector<std::string> argv_;
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  int stderr_fd_ = -1;
  std::optional<ExitStatus> status_;
  bool killed_ = false;
};

}  // namespace grindid::process
