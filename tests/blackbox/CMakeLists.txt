# What the blackbox suites (tests/pipeline, tests/faults) share: the PipelineTest fixture that
# starts the real executables (as tests/support's LoggedProcess) and the questions asked of a
# recorded database. The fixture's test_config() reads tests/pipeline/configs.
add_library(grindid_blackbox STATIC
  pipeline_fixture.cpp
  db_checks.cpp)
target_include_directories(grindid_blackbox PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grindid_blackbox PUBLIC grindid_test_process grindid_store GTest::gtest
  PRIVATE grindid_config grindid_sim)
target_compile_definitions(grindid_blackbox PUBLIC
  GRINDID_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  GRINDID_PIPELINE_CONFIG_DIR="${CMAKE_SOURCE_DIR}/tests/pipeline/configs")
