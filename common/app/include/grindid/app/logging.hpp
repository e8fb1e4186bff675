// spdlog set-up shared by every executable.
#pragma once

#include <string>

namespace grindid::app {

// Configures the default logger: stderr, "[time] [name] [level] message".
// Throws std::invalid_argument for an unknown level name.
void setup_logging(const std::string& program_name, const std::string& level);

}  // namespace grindid::app
