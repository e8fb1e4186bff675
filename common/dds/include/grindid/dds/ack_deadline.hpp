// How long a service that is ending waits for its last acknowledgements.
#pragma once

#include <chrono>
#include <functional>

namespace grindid::dds {

// A normal end waits up to `normal` for the readers (they are slow but alive: what they have not
// acknowledged yet is worth waiting for). Once a stop is requested (SIGTERM), the wait ends at
// most `after_stop` later, whatever the readers do, so a dead reader or one that never
// acknowledges cannot keep a stopping process alive. Several waits share one deadline.
class AckDeadline {
 public:
  using Clock = std::chrono::steady_clock;

  AckDeadline(std::chrono::milliseconds normal, std::chrono::milliseconds after_stop,
              std::function<bool()> stop_requested);

  // Time left (zero once passed); a stop requested since the last call shortens it.
  std::chrono::milliseconds remaining();

 private:
  Clock::time_point deadline_;
  std::chrono::milliseconds after_stop_;
  std::function<bool()> stop_requested_;
  bool stop_seen_ = false;
};

}  // namespace grindid::dds
