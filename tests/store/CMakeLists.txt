add_executable(grindid_store_tests
  schema_test.cpp
  record_writer_test.cpp
  storage_fault_test.cpp
  queries_test.cpp
  store_uri_test.cpp
  advisories_test.cpp
  skips_test.cpp)
target_link_libraries(grindid_store_tests PRIVATE grindid_store GTest::gtest_main)
gtest_discover_tests(grindid_store_tests)
