#include "pacer.hpp"

#include <algorithm>
#include <thread>
#include <utility>

namespace grindid::acquisition {

Pacer::Pacer(double speed, std::function<bool()> stop_requested)
    : speed_(speed), stop_requested_(std::move(stop_requested)) {}

bool Pacer::wait_until_due(double time_s) {
  if (speed_ <= 0.0) return !stop_requested_();
  const auto now = std::chrono::steady_clock::now();
  if (!first_time_s_) {
    first_time_s_ = time_s;
    start_ = now;
  }
  const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>((time_s - *first_time_s_) / speed_));
  // Sleep in short slices so a stop request is seen promptly.
  const auto slice = std::chrono::milliseconds(50);
  while (std::chrono::steady_clock::now() < due) {
    if (stop_requested_()) return false;
    std::this_thread::sleep_until(std::min(due, std::chrono::steady_clock::now() + slice));
  }
  return !stop_requested_();
}

}  // namespace grindid::acquisition
