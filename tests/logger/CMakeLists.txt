# The logger's pieces that need no DDS: storage alarm, origin filter, follower watch, advisory
# filter, the queue between its threads.
grindid_require_targets(tests/logger grindid_logger_core)
add_executable(grindid_logger_tests advisory_filter_test.cpp follower_watch_test.cpp
  origin_filter_test.cpp owner_names_test.cpp row_queue_test.cpp storage_alarm_test.cpp)
target_link_libraries(grindid_logger_tests PRIVATE grindid_logger_core GTest::gtest_main)
gtest_discover_tests(grindid_logger_tests TEST_PREFIX "logger.")

# The real grindid-logger recording advisories published by the test. DDS domains (keep them
# unique): 197 TheLoggerStoresValidAdvisoriesOnceAndRefusesAndCountsTheRest, 220
# AStopWritesEverythingTheReadersAndTheQueueStillHold.
grindid_require_targets(tests/logger grindid-logger grindid_blackbox grindid_dds)
add_executable(grindid_logger_dds_tests logger_advisories_test.cpp logger_stop_drain_test.cpp)
target_link_libraries(grindid_logger_dds_tests PRIVATE grindid_blackbox grindid_store grindid_dds
  GTest::gtest_main)
add_dependencies(grindid_logger_dds_tests grindid-logger)
gtest_discover_tests(grindid_logger_dds_tests TEST_PREFIX "logger.dds." PROPERTIES TIMEOUT 60
  DISCOVERY_TIMEOUT 30)
