add_executable(grindid_sim_tests
  simulator_determinism_test.cpp
  simulator_statistics_test.cpp
  simulator_identifiability_test.cpp
  simulator_validation_test.cpp
  simulation_csv_test.cpp
  raw_channels_test.cpp
  flexible_manipulator_test.cpp)
target_link_libraries(grindid_sim_tests PRIVATE grindid_sim GTest::gtest_main)
gtest_discover_tests(grindid_sim_tests)
