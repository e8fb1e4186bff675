grindid_require_targets(services/logger grindid_config grindid_dds grindid_store)
add_executable(grindid-logger
  main.cpp
  logger_app.cpp
  logger_config.cpp
  progress_log.cpp
  row_conversion.cpp)
target_link_libraries(grindid-logger PRIVATE grindid_app grindid_config grindid_dds grindid_store)
