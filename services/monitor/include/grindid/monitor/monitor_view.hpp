// Turns a monitor snapshot into terminal text: plain lines for scripts (--once), or a full
// screen redraw with ANSI cursor codes for the live view. No curses: works over ssh.
#pragma once

#include <cstdint>
#include <string>

#include "grindid/monitor/monitor_model.hpp"

namespace grindid::monitor {

struct ViewOptions {
  bool ansi = false;  // clear the screen and home the cursor before the frame
  int domain_id = 0;
  std::string clock_text;  // wall-clock time shown in the heading (empty: none)
  std::string footer;      // e.g. "Ctrl-C to quit"
};

std::string render(const Snapshot& snapshot, const ViewOptions& options);

// "16400 +- 12.3" (value with 5 significant digits, sd with 3; ASCII for any terminal); "-" when
// unknown.
std::string value_with_sd(double value, double sd);

// "sim-7@1a2b3c": a source with the last 6 hex digits of its stream's epoch, enough to tell a
// restarted source's new stream from the old one; just the id for epoch 0 (none).
std::string stream_name(const std::string& source_id, std::uint64_t epoch);

}  // namespace grindid::monitor
