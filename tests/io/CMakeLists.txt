add_executable(grindid_io_tests
  contact_csv_reader_test.cpp
  malformed_rows_test.cpp
  estimate_csv_writer_test.cpp)
target_link_libraries(grindid_io_tests PRIVATE grindid_io grindid_sim GTest::gtest_main)
gtest_discover_tests(grindid_io_tests)
