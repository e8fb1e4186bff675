add_executable(grindid_preprocess_tests
  velocity_differentiator_test.cpp
  complementary_fusion_test.cpp
  motion_paths_test.cpp
  channel_skew_test.cpp
  force_tare_test.cpp
  contact_detector_test.cpp
  decimation_test.cpp)
target_link_libraries(grindid_preprocess_tests PRIVATE grindid_preprocess GTest::gtest_main)
gtest_discover_tests(grindid_preprocess_tests)
