add_executable(grindid_analysis_tests
  batch_fit_test.cpp
  settled_test.cpp
  settled_table_test.cpp)
target_link_libraries(grindid_analysis_tests PRIVATE grindid_analysis GTest::gtest_main)
gtest_discover_tests(grindid_analysis_tests)
