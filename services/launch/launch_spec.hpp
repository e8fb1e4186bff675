// What grindid-launch starts: the processes of a launch file and how each one ends
// (see launch_file.hpp for the YAML form).
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace grindid::launch {

enum class Role {
  kSource,    // the run ends when every source has exited
  kWorker,    // exits by itself after the sources (e.g. estimators with --exit-when-finished)
  kService,   // runs until stopped: SIGTERM once the workers finished, before the recorders,
              // so they record all it published (the advisor)
  kRecorder,  // stopped with SIGTERM last, once sources, workers and services are gone (the
              // logger)
};

const char* role_name(Role role);

// What the launcher does when a process fails (non-zero exit, or killed by a signal it was not
// sent by the launcher).
enum class RestartPolicy {
  kNo,         // report it; a failed worker leaves the others running, a source or recorder
               // stops the cell; the launcher exits non-zero at the end
  kOnFailure,  // start it again after a growing back-off, up to restart_limit times
};

struct RestartSpec {
  RestartPolicy policy = RestartPolicy::kNo;
  std::chrono::milliseconds backoff{1000};  // before the first restart; doubles each time
  int limit = 3;                            // restarts, then it counts as failed for good
};

// Wait before restart number `restart` (1, 2, ...): backoff * 2^(restart - 1), at most 60 s.
std::chrono::milliseconds restart_delay(const RestartSpec& spec, int restart);

struct ProcessSpec {
  std::string name;
  std::string executable;  // as written, variables expanded
  std::vector<std::string> args;
  Role role = Role::kWorker;
  std::chrono::milliseconds start_delay{0};
  bool pass_domain = true;
  RestartSpec restart;
};

struct LaunchSpec {
  std::optional<int> domain_id;
  std::chrono::milliseconds stop_timeout{5000};
  std::chrono::milliseconds finish_timeout{60000};
  std::vector<ProcessSpec> processes;
  std::vector<ProcessSpec> after;
};

// Expands ${NAME}; returns std::nullopt naming nothing when a variable is undefined (the
// caller reports the key). "$$" is a literal '$'.
std::optional<std::string> expand_variables(const std::string& text,
                                            const std::map<std::string, std::string>& vars,
                                            std::string* undefined = nullptr);

}  // namespace grindid::launch
