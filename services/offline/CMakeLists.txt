# grindid-offline: runs every configured estimator over a contact CSV and prints Table 2.
grindid_require_targets(services/offline grindid_estimation)
# Everything but main() is a library, so tests can drive the pieces directly.
add_library(grindid_offline_service STATIC
  src/offline_config.cpp
  src/offline_run.cpp
  src/progress_reporter.cpp
  src/write_simulation.cpp)
target_include_directories(grindid_offline_service PUBLIC src)
target_link_libraries(grindid_offline_service PUBLIC
  grindid_app grindid_config grindid_io grindid_sim grindid_analysis grindid_estimation
  spdlog::spdlog)

add_executable(grindid-offline src/main.cpp)
target_link_libraries(grindid-offline PRIVATE grindid_offline_service)
