# grindid-monitor: the table model without DDS, and runs against a small publisher.
# DDS domain ids of this suite: 81 (--once), 82 (live view).
add_executable(grindid_monitor_model_tests monitor_model_test.cpp advisory_board_test.cpp)
target_link_libraries(grindid_monitor_model_tests PRIVATE grindid_monitor_model GTest::gtest_main)
gtest_discover_tests(grindid_monitor_model_tests TEST_PREFIX "monitor." DISCOVERY_TIMEOUT 30)

grindid_require_targets(tests/monitor grindid-monitor grindid_dds)
add_executable(grindid_monitor_test_publisher test_publisher.cpp)
target_link_libraries(grindid_monitor_test_publisher PRIVATE grindid_dds CLI11::CLI11)

add_test(NAME monitor.help COMMAND grindid-monitor --help)
add_test(NAME monitor.once_lists_estimators
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/monitor_once_test.sh
    $<TARGET_FILE:grindid_monitor_test_publisher> $<TARGET_FILE:grindid-monitor> 81)
add_test(NAME monitor.live_view_redraws
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/monitor_live_test.sh
    $<TARGET_FILE:grindid_monitor_test_publisher> $<TARGET_FILE:grindid-monitor> 82)
set_tests_properties(monitor.once_lists_estimators monitor.live_view_redraws PROPERTIES
  TIMEOUT 30 PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL:")
