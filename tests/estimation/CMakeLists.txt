# Unit tests of the estimation core.
add_executable(grindid_estimation_tests
  config_test.cpp
  convergence_test.cpp
  damping_shift_test.cpp
  hunt_crossley_test.cpp
  innovation_monitor_test.cpp
  model_mismatch_test.cpp
  rls_filter_test.cpp
  state_restore_test.cpp
  robustness_test.cpp
  ukf_linear_kf_test.cpp)
target_link_libraries(grindid_estimation_tests PRIVATE grindid_estimation grindid_analysis
                      GTest::gtest_main)
gtest_discover_tests(grindid_estimation_tests PROPERTIES LABELS estimation)

# Replaces the global allocation functions, so it is a program of its own.
add_executable(grindid_estimation_allocation_tests no_allocation_test.cpp)
target_link_libraries(grindid_estimation_allocation_tests PRIVATE grindid_estimation
                      GTest::gtest_main)
gtest_discover_tests(grindid_estimation_allocation_tests PROPERTIES LABELS estimation)

# The default tuning against the project's grinding simulator.
if(TARGET grindid_sim)
  add_executable(grindid_estimation_sim_tests simulator_bar_test.cpp exponent_bias_test.cpp
                                             settling_test.cpp information_limit_test.cpp
                                             force_offset_test.cpp
                                             innovation_monitor_sim_test.cpp)
  target_link_libraries(grindid_estimation_sim_tests PRIVATE grindid_estimation grindid_sim
                        grindid_analysis GTest::gtest_main)
  gtest_discover_tests(grindid_estimation_sim_tests PROPERTIES LABELS estimation)
endif()
