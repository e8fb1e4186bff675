grindid_require_targets(services/summary grindid_config grindid_analysis grindid_store)
add_executable(grindid-summary
  main.cpp
  db_summary.cpp
  summary_config.cpp)
target_link_libraries(grindid-summary PRIVATE grindid_app grindid_config grindid_analysis
  grindid_store)
