add_executable(grindid_config_tests
  mapping_reader_test.cpp
  duration_test.cpp
  estimator_entry_test.cpp
  estimator_keys_sync_test.cpp
  input_mapping_test.cpp
  simulation_entry_test.cpp
  example_configs_test.cpp)
target_link_libraries(grindid_config_tests PRIVATE grindid_config GTest::gtest_main)
target_compile_definitions(grindid_config_tests PRIVATE
  GRINDID_CONFIG_DIR="${GRINDID_CONFIG_DIR}"
  GRINDID_ESTIMATOR_HEADER="${PROJECT_SOURCE_DIR}/common/estimation/include/grindid/estimation/estimator.hpp")
gtest_discover_tests(grindid_config_tests)
