# The process-spawning library, with /bin/sh children.
add_executable(grindid_process_tests process_test.cpp)
target_link_libraries(grindid_process_tests PRIVATE grindid_process GTest::gtest_main)
gtest_discover_tests(grindid_process_tests TEST_PREFIX "process.")
