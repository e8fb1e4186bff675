// One child process with its stdout and stderr on pipes, so the launcher can prefix its lines.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace grindid::launch {

// How a child ended: exit code, or the signal that killed it.
struct ExitStatus {
  int code = 0;    // valid when !signaled
  int signal = 0;  // valid when signaled
  bool signaled = false;

  bool success() const { return !signaled && code == 0; }
  std::string describe() const;  // "exit 0", "exit 3", "killed by SIGKILL"
};

class ChildProcess {
 public:
  // Starts argv[0] (a path, or a name looked up in PATH) with argv. The child gets its own
  // process group (so a terminal's Ctrl-C reaches only the launcher, which stops the children
  // in order), stdin from /dev/null, and SIGTERM when the launcher dies. Throws
  // std::runtime_error if the program cannot be started.
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();  // kills a child that is still running, and reaps it
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Read ends of the child's stdout and stderr; -1 once closed by close_stdout/close_stderr.
  int stdout_fd() const { return stdout_fd_; }
  int stderr_fd() const { return stderr_fd_; }
  void close_stdout();
  void close_stderr();

  // Sends a signal to the child (no-op once it has exited).
  void send(int signal);
  // Reaps the child if it has exited (never blocks); returns its status once it has.
  const std::optional<ExitStatus>& poll();
  bool running() { return !poll().has_value(); }

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  int stderr_fd_ = -1;
  std::optional<ExitStatus> status_;
};

}  // namespace grindid::launch
