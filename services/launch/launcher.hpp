// grindid-launch's supervisor: starts the processes of a launch spec, prefixes their output,
// and ends the run in order: sources end -> workers finish by themselves -> services get SIGTERM
// -> recorders get SIGTERM. A failed process with restart: on-failure is started again after its
// back-off (up to restart_limit times). A worker or service that fails for good is reported and the
// others run on (the exit code says it); a source or recorder that fails for good, a start-up
// failure or a stop request stops the cell: SIGTERM sources, workers and services, then recorders;
// SIGKILL whatever outlives stop_timeout.
#pragma once

#include <atomic>
#include <chrono>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "launch_spec.hpp"

namespace grindid::app {
class StopSignal;
}

namespace grindid::launch {

struct LauncherOptions {
  std::string bin_dir;           // where relative executables are found
  std::optional<int> domain_id;  // --domain: overrides the spec's domain
  bool colour = false;
};

class Launcher {
 public:
  // Resolves every executable first, so a typo fails before anything starts (throws).
  Launcher(LaunchSpec spec, LauncherOptions options);
  ~Launcher();
  Launcher(const Launcher&) = delete;
  Launcher& operator=(const Launcher&) = delete;

  // Returns 0 when every child (and after-command) succeeded, 1 when one failed (also a worker
  // that the cell ran on without), 128 + signal when stopped by a signal (130 for Ctrl-C).
  int run(const app::StopSignal* signal = nullptr);
  // Thread-safe: stops the run as Ctrl-C would.
  void stop();

 private:
  struct Child;
  enum class Phase {
    kStarting,
    kRunning,
    kFinishing,
    kStoppingServices,
    kStoppingOthers,
    kStoppingRecorders,
    kDone
  };
  using Roles = std::initializer_list<Role>;

  void start(Child& child, const char* kind);
  void pump(std::chrono::milliseconds timeout);
  void reap();
  // Marks the run failed; stop_the_cell: and stops every process.
  void fail(bool stop_the_cell);
  // Schedules a restart if the child's policy allows one now; false when it does not.
  bool schedule_restart(Child& child, const std::string& how);
  void restart_due();
  void cancel_restarts();
  void drain_output(Child& child);
  bool stop_wanted(const app::StopSignal* signal);
  void begin_abort();
  void step_phase();
  // Whether every started child of these roles has exited / sends them the signal.
  bool all_exited(Roles roles) const;
  void signal_all(int signal, Roles roles);
  void run_after_commands(const app::StopSignal* signal);
  void finish_output();
  std::vector<std::string> command_line(const ProcessSpec& spec) const;

  LaunchSpec spec_;
  LauncherOptions options_;
  std::optional<int> domain_id_;
  std::vector<std::unique_ptr<Child>> children_;
  std::vector<std::unique_ptr<Child>> after_;
  Phase phase_ = Phase::kStarting;
  std::chrono::steady_clock::time_point deadline_;
  bool failed_ = false;  // the exit code will say so
  bool abort_ = false;   // ... and the cell is being stopped because of it
  int stop_signal_ = 0;
  std::atomic<bool> stop_requested_{false};
};

}  // namespace grindid::launch
