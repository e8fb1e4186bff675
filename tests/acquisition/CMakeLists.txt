# Live sources of grindid-acquisition (netft, stream, alignment, bad input).
# DDS domain ids of this suite: 100-109.
#   100 NetftBar.StandInSensorThroughAcquisitionIntoTheLogger
if(NOT TARGET grindid_acquisition_service)
  return()
endif()

# The stand-in Net F/T sensor (also used by tests/bench/netft_rate.sh).
add_executable(grindid_fake_netft_sensor fake_netft_sensor.cpp)
target_link_libraries(grindid_fake_netft_sensor PRIVATE grindid_netft CLI11::CLI11)

add_executable(grindid_acquisition_unit_tests
  input_aligner_test.cpp
  live_options_test.cpp
  rate_limited_log_test.cpp)
target_link_libraries(grindid_acquisition_unit_tests PRIVATE grindid_acquisition_service
  GTest::gtest_main)
gtest_discover_tests(grindid_acquisition_unit_tests TEST_PREFIX "acquisition.")

# Loopback UDP against the stand-in sensor process (no DDS).
add_executable(grindid_acquisition_socket_tests
  ${PROJECT_SOURCE_DIR}/tests/dds/support/child_process.cpp
  netft_fake_sensor_test.cpp)
target_include_directories(grindid_acquisition_socket_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/dds/support)
target_link_libraries(grindid_acquisition_socket_tests PRIVATE grindid_acquisition_service
  GTest::gtest_main)
find_program(FASTDDS_TOOL fastdds REQUIRED)
target_compile_definitions(grindid_acquisition_socket_tests PRIVATE
  GRINDID_FAKE_NETFT="$<TARGET_FILE:grindid_fake_netft_sensor>"
  GRINDID_FASTDDS_TOOL="${FASTDDS_TOOL}")
add_dependencies(grindid_acquisition_socket_tests grindid_fake_netft_sensor)
gtest_discover_tests(grindid_acquisition_socket_tests TEST_PREFIX "acquisition."
  PROPERTIES TIMEOUT 60)
