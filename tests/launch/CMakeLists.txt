# grindid-launch's supervision, with /bin/sh children standing in for the services.
grindid_require_targets(tests/launch grindid_launch_file)
add_executable(grindid_launch_tests
  executable_path_test.cpp
  line_prefixer_test.cpp
  launcher_test.cpp
  launch_file_test.cpp)
target_link_libraries(grindid_launch_tests PRIVATE grindid_launch_core grindid_launch_file
  GTest::gtest_main)
target_compile_definitions(grindid_launch_tests PRIVATE GRINDID_CONFIG_DIR="${GRINDID_CONFIG_DIR}")
gtest_discover_tests(grindid_launch_tests)

# The executable itself: --help and a start-up failure (a clear nonzero exit).
add_test(NAME launch.help COMMAND grindid-launch --help)
add_test(NAME launch.missing_executable_fails
  COMMAND ${CMAKE_COMMAND} -DLAUNCH=$<TARGET_FILE:grindid-launch>
          -DFILE=${CMAKE_CURRENT_SOURCE_DIR}/missing_executable.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
