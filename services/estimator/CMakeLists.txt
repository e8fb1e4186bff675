# Waits for its dependencies' folders so a partial tree still configures.
if(NOT (TARGET grindid_config AND TARGET grindid_dds AND TARGET grindid_estimation))
  message(STATUS "grindid-estimator skipped: grindid_config/dds/estimation not available yet")
  return()
endif()
# Everything but main() is a library, so tests can drive the pieces directly.
add_library(grindid_estimator_service STATIC
  src/estimator_app.cpp
  src/estimator_options.cpp
  src/sample_answerer.cpp
  src/stream_tracker.cpp)
target_include_directories(grindid_estimator_service PUBLIC src)
target_link_libraries(grindid_estimator_service PUBLIC
  grindid_app grindid_config grindid_dds grindid_estimation spdlog::spdlog)

add_executable(grindid-estimator src/main.cpp)
target_link_libraries(grindid-estimator PRIVATE grindid_estimator_service)
