// How a child process ended, decoded from waitpid's status.
#pragma once

#include <string>

namespace grindid::process {

struct ExitStatus {
  int code = 0;    // valid when !signaled
  int signal = 0;  // valid when signaled
  bool signaled = false;

  static ExitStatus from_wait_status(int raw);

  bool success() const { return !signaled && code == 0; }
  // The shell's convention: the exit code, or 128 + the signal.
  int shell_code() const { return signaled ? 128 + signal : code; }
  std::string describe() const;  // "exit 0", "exit 3", "killed by SIGKILL"
};

// "SIGTERM", or "signal 77" for a number without a name.
std::string signal_name(int number);

}  // namespace grindid::process
