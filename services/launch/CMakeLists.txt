# The process supervision is a library so tests/launch can exercise it without YAML.
add_library(grindid_launch_core STATIC
  executable_path.cpp
  launch_spec.cpp
  launcher.cpp
  line_prefixer.cpp)
target_include_directories(grindid_launch_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grindid_launch_core PUBLIC grindid_app grindid_process spdlog::spdlog)

grindid_require_targets(services/launch grindid_config)
add_library(grindid_launch_file STATIC launch_file.cpp)
target_include_directories(grindid_launch_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grindid_launch_file PUBLIC grindid_launch_core grindid_config)

add_executable(grindid-launch main.cpp)
target_link_libraries(grindid-launch PRIVATE grindid_launch_core grindid_launch_file grindid_app)
