# The logger's pieces that need no DDS: storage alarm, origin filter, follower watch.
grindid_require_targets(tests/logger grindid_logger_core)
add_executable(grindid_logger_tests follower_watch_test.cpp origin_filter_test.cpp
  storage_alarm_test.cpp)
target_link_libraries(grindid_logger_tests PRIVATE grindid_logger_core GTest::gtest_main)
gtest_discover_tests(grindid_logger_tests TEST_PREFIX "logger.")
