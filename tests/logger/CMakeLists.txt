# The logger's pieces that need no DDS: its storage alarm.
grindid_require_targets(tests/logger grindid_logger_core)
add_executable(grindid_logger_tests origin_filter_test.cpp storage_alarm_test.cpp)
target_link_libraries(grindid_logger_tests PRIVATE grindid_logger_core GTest::gtest_main)
gtest_discover_tests(grindid_logger_tests TEST_PREFIX "logger.")
