# Waits for its dependencies' folders so a partial tree still configures.
if(NOT (TARGET grindid_config AND TARGET grindid_dds AND TARGET grindid_store))
  message(STATUS "grindid-logger skipped: grindid_config/grindid_dds not available yet")
  return()
endif()
add_executable(grindid-logger
  main.cpp
  logger_app.cpp
  logger_config.cpp
  progress_log.cpp
  row_conversion.cpp)
target_link_libraries(grindid-logger PRIVATE grindid_app grindid_config grindid_dds grindid_store)
