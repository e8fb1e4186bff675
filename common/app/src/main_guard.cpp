#include "grindid/app/main_guard.hpp"

#include <spdlog/spdlog.h>

#include <exception>
#include <iostream>

namespace grindid::app {

int guarded_main(const std::string& program_name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::exception& error) {
    // The logger may not be set up yet (e.g. a bad --log-level), so write to stderr directly.
    std::cerr << program_name << ": error: " << error.what() << std::endl;
    spdlog::shutdown();
    return 1;
  }
}

}  // namespace grindid::app
