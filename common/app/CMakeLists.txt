# Shared plumbing for every executable: CLI options, logging, signals, error reporting.
add_library(grindid_app
  src/cli.cpp
  src/domain_id.cpp
  src/logging.cpp
  src/stop_signal.cpp
  src/main_guard.cpp
  src/rate_limited_log.cpp)
target_include_directories(grindid_app PUBLIC include)
target_link_libraries(grindid_app PUBLIC CLI11::CLI11 spdlog::spdlog)
