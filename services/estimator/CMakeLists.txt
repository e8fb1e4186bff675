grindid_require_targets(services/estimator grindid_checkpoint grindid_config grindid_dds
                        grindid_estimation)
# Everything but main() is a library, so tests can drive the pieces directly.
add_library(grindid_estimator_service STATIC
  src/estimator_app.cpp
  src/estimator_options.cpp
  src/held_epoch.cpp
  src/checkpoint_keeper.cpp
  src/resume_decision.cpp
  src/sample_answerer.cpp
  src/source_loss_watch.cpp
  src/stream_tracker.cpp)
target_include_directories(grindid_estimator_service PUBLIC src)
target_link_libraries(grindid_estimator_service PUBLIC
  grindid_app grindid_checkpoint grindid_config grindid_dds grindid_estimation spdlog::spdlog)

add_executable(grindid-estimator src/main.cpp)
target_link_libraries(grindid-estimator PRIVATE grindid_estimator_service)
