grindid_require_targets(services/acquisition grindid_config grindid_dds grindid_io grindid_sim)
# Everything but main() is a library, so tests can drive the pieces directly.
add_library(grindid_acquisition_service STATIC
  src/acquisition_app.cpp
  src/acquisition_options.cpp
  src/pacer.cpp
  src/replay_source.cpp
  src/sim_source.cpp
  src/stream_publisher.cpp)
target_include_directories(grindid_acquisition_service PUBLIC src)
target_link_libraries(grindid_acquisition_service PUBLIC
  grindid_app grindid_config grindid_dds grindid_io grindid_sim spdlog::spdlog)

add_executable(grindid-acquisition src/main.cpp)
target_link_libraries(grindid-acquisition PRIVATE grindid_acquisition_service)
