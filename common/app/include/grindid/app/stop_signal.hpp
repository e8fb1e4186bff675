// Turns SIGINT/SIGTERM into a flag the main loop polls, so services stop cleanly.
#pragma once

#include <chrono>

namespace grindid::app {

class StopSignal {
 public:
  // Installs the handlers; one instance per process.
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  bool requested() const;
  // Sleeps up to timeout, returning early (true) once a stop was requested.
  bool wait_for(std::chrono::milliseconds timeout) const;
  // Asks for a stop from inside the program (e.g. the work is done).
  void request();
  // The signal that asked for the stop, or 0.
  int signal_number() const;
};

}  // namespace grindid::app
