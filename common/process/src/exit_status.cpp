#include "grindid/process/exit_status.hpp"

#include <sys/wait.h>

#include <cstring>

namespace grindid::process {

ExitStatus ExitStatus::from_wait_status(int raw) {
  ExitStatus status;
  if (WIFSIGNALED(raw)) {
    status.signaled = true;
    status.signal = WTERMSIG(raw);
  } else {
    status.code = WEXITSTATUS(raw);
  }
  return status;
}

std::string ExitStatus::describe() const {
  if (signaled) return "killed by " + signal_name(signal);
  return "exit " + std::to_string(code);
}

std::string signal_name(int number) {
  const char* abbrev = sigabbrev_np(number);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(number);
}

}  // namespace grindid::process
