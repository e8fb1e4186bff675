# Live sources of grindid-acquisition (netft, stream, alignment, bad input).
# DDS domain ids of this suite: 100-109.
#   100 NetftBar.StandInSensorThroughAcquisitionIntoTheLogger
#   101-108 free (200-209: tests/faults QueueAndHostage*, tests/dds flow control)
#   109 tests/bench/netft_rate.sh (a benchmark run by hand, default -d)
grindid_require_targets(tests/acquisition grindid_acquisition_service)

# The stand-in Net F/T sensor (also used by tests/bench/netft_rate.sh).
add_executable(grindid_fake_netft_sensor fake_netft_sensor.cpp)
target_link_libraries(grindid_fake_netft_sensor PRIVATE grindid_netft CLI11::CLI11)

add_executable(grindid_acquisition_unit_tests
  batch_plan_test.cpp
  bounded_queue_test.cpp
  input_aligner_test.cpp
  live_options_test.cpp
  queued_publisher_test.cpp
  rate_limited_log_test.cpp
  stream_epoch_test.cpp)
target_link_libraries(grindid_acquisition_unit_tests PRIVATE grindid_acquisition_service
  GTest::gtest_main)
target_compile_definitions(grindid_acquisition_unit_tests PRIVATE
  GRINDID_CONFIG_DIR="${GRINDID_CONFIG_DIR}")
gtest_discover_tests(grindid_acquisition_unit_tests TEST_PREFIX "acquisition.")

# Loopback sockets and pipes (no DDS): the stand-in sensor process, the stream input.
add_executable(grindid_acquisition_socket_tests
  live_alignment_test.cpp
  netft_fake_sensor_test.cpp
  stream_input_test.cpp)
target_link_libraries(grindid_acquisition_socket_tests PRIVATE grindid_acquisition_service
  grindid_test_process GTest::gtest_main)
target_compile_definitions(grindid_acquisition_socket_tests PRIVATE
  GRINDID_FAKE_NETFT="$<TARGET_FILE:grindid_fake_netft_sensor>")
add_dependencies(grindid_acquisition_socket_tests grindid_fake_netft_sensor)
gtest_discover_tests(grindid_acquisition_socket_tests TEST_PREFIX "acquisition."
  PROPERTIES TIMEOUT 60)

# The live bar: the stand-in sensor, grindid-acquisition and grindid-logger as processes (DDS).
if(TARGET grindid-logger AND TARGET grindid_store)
  add_executable(grindid_netft_bar_test netft_bar_test.cpp)
  target_link_libraries(grindid_netft_bar_test PRIVATE grindid_test_process grindid_store
    GTest::gtest_main)
  target_compile_definitions(grindid_netft_bar_test PRIVATE
    GRINDID_FAKE_NETFT="$<TARGET_FILE:grindid_fake_netft_sensor>"
    GRINDID_ACQUISITION="$<TARGET_FILE:grindid-acquisition>"
    GRINDID_LOGGER="$<TARGET_FILE:grindid-logger>")
  add_dependencies(grindid_netft_bar_test grindid_fake_netft_sensor grindid-acquisition
    grindid-logger)
  gtest_discover_tests(grindid_netft_bar_test TEST_PREFIX "acquisition."
    PROPERTIES TIMEOUT 120 LABELS dds)
endif()
