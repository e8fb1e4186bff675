# The advisor's rules and the controller feed on the simulated cell, in process (no DDS).
# grindid-advisor between the real executables: tests/pipeline/advisor_test.cpp.
add_executable(grindid_advisor_tests
  advisor_sim_test.cpp
  silence_check_test.cpp)
target_link_libraries(grindid_advisor_tests PRIVATE grindid_advisor grindid_sim grindid_estimation
  GTest::gtest_main)
gtest_discover_tests(grindid_advisor_tests TEST_PREFIX "advisor.")

