// The monitor's clock: steady, so ages and rates survive wall-clock steps; tests drive it with
// time points of their own.
#pragma once

#include <chrono>

namespace grindid::monitor {

using Clock = std::chrono::steady_clock;
using TimePoint = Clock::time_point;

}  // namespace grindid::monitor
