#include "grindid/dds/ack_deadline.hpp"

#include <algorithm>

namespace grindid::dds {

AckDeadline::AckDeadline(std::chrono::milliseconds normal, std::chrono::milliseconds after_stop,
                         std::function<bool()> stop_requested)
    : deadline_(Clock::now() + normal),
      after_stop_(after_stop),
      stop_requested_(std::move(stop_requested)) {}

std::chrono::milliseconds AckDeadline::remaining() {
  const auto now = Clock::now();
  if (!stop_seen_ && stop_requested_ && stop_requested_()) {
    stop_seen_ = true;
    deadline_ = std::min(deadline_, now + after_stop_);
  }
  if (now >= deadline_) return std::chrono::milliseconds(0);
  return std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - now);
}

}  // namespace grindid::dds
