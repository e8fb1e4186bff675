grindid_require_targets(services/logger grindid_config grindid_dds grindid_store)
# What tests/logger exercises without DDS.
add_library(grindid_logger_core STATIC
  advisory_filter.cpp
  follower_watch.cpp
  origin_filter.cpp
  owner_names.cpp
  progress_log.cpp
  row_queue.cpp
  storage_alarm.cpp)
target_include_directories(grindid_logger_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grindid_logger_core PUBLIC grindid_app grindid_store grindid_source_watchdog
  PRIVATE spdlog::spdlog)

add_executable(grindid-logger
  main.cpp
  logger_app.cpp
  logger_config.cpp
  row_conversion.cpp)
target_link_libraries(grindid-logger PRIVATE grindid_logger_core grindid_app grindid_config
  grindid_dds grindid_store)
