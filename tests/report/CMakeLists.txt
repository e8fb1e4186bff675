# Tests of grindid_report and grindid-report on synthetic logger databases built with sqlite3.
add_library(grindid_report_test_support STATIC test_database.cpp)
target_include_directories(grindid_report_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The estimation core says which algorithms estimate n (the synthetic estimates follow it).
target_link_libraries(grindid_report_test_support PUBLIC grindid_estimation SQLite::SQLite3)

add_executable(grindid_report_tests
  advisories_report_test.cpp
  statistics_test.cpp
  table_test.cpp
  report_run_test.cpp
  stream_epochs_test.cpp
  unsettled_segment_test.cpp)
target_link_libraries(grindid_report_tests PRIVATE grindid_report grindid_report_test_support
  grindid_analysis grindid_store GTest::gtest_main)
gtest_discover_tests(grindid_report_tests TEST_PREFIX "report." DISCOVERY_TIMEOUT 30)

add_executable(grindid_report_cli_tests report_cli_test.cpp)
target_link_libraries(grindid_report_cli_tests PRIVATE grindid_report_test_support grindid_process
  GTest::gtest_main)
target_compile_definitions(grindid_report_cli_tests PRIVATE
  GRINDID_REPORT_EXE="$<TARGET_FILE:grindid-report>"
  GRINDID_REPORT_CONFIG="${GRINDID_CONFIG_DIR}/report.yaml")
add_dependencies(grindid_report_cli_tests grindid-report)
gtest_discover_tests(grindid_report_cli_tests TEST_PREFIX "report.cli." DISCOVERY_TIMEOUT 30)

if(TARGET grindid-summary)
  add_executable(grindid_summary_cli_tests summary_cli_test.cpp)
  target_link_libraries(grindid_summary_cli_tests PRIVATE grindid_report_test_support
    grindid_process GTest::gtest_main)
  target_compile_definitions(grindid_summary_cli_tests PRIVATE
    GRINDID_SUMMARY_EXE="$<TARGET_FILE:grindid-summary>")
  add_dependencies(grindid_summary_cli_tests grindid-summary)
  gtest_discover_tests(grindid_summary_cli_tests TEST_PREFIX "summary.cli." DISCOVERY_TIMEOUT 30)
endif()

# On a simulated run (simulator + estimation core + the logger's writer), when those are built.
if(TARGET grindid_sim AND TARGET grindid_estimation AND TARGET grindid_config)
  add_executable(grindid_report_sim_tests sim_report_test.cpp)
  target_link_libraries(grindid_report_sim_tests PRIVATE grindid_report grindid_report_test_support
    grindid_store grindid_sim
    grindid_estimation grindid_config GTest::gtest_main)
  target_compile_definitions(grindid_report_sim_tests PRIVATE
    GRINDID_OFFLINE_CONFIG="${GRINDID_CONFIG_DIR}/offline.yaml")
  gtest_discover_tests(grindid_report_sim_tests TEST_PREFIX "report.sim." DISCOVERY_TIMEOUT 30)
endif()
