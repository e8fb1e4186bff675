# Waits for its dependencies' folders so a partial tree still configures.
if(NOT (TARGET grindid_config AND TARGET grindid_analysis AND TARGET grindid_store))
  message(STATUS "grindid-summary skipped: grindid_config/grindid_analysis not available yet")
  return()
endif()
add_executable(grindid-summary
  main.cpp
  db_summary.cpp
  summary_config.cpp)
target_link_libraries(grindid-summary PRIVATE grindid_app grindid_config grindid_analysis
  grindid_store)
