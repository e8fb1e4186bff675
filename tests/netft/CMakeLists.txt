# Pure unit tests of the Net F/T RDT codec and sequence tracker (no sockets, no DDS).
add_executable(grindid_netft_tests
  rdt_codec_test.cpp
  rdt_sequence_tracker_test.cpp
  rdt_fuzz_test.cpp)
target_link_libraries(grindid_netft_tests PRIVATE grindid_netft GTest::gtest_main)
gtest_discover_tests(grindid_netft_tests TEST_PREFIX "netft.")
