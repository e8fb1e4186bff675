# Tests of the DDS layer (grindid_msgs, grindid_dds) and of grindid-acquisition/grindid-estimator.
#
# DDS domain ids: every test that creates a participant uses its own id (tests/dds/test_domains.hpp),
# so `ctest -j` never mixes two tests' traffic. This suite owns 40-59:
#   40 wire names            41 checked create_* helpers   42 QoS profiles
#   43 typed pub/sub         44 listener + late reader     45 wait-for-readers timeout
#   50 pipeline (2 estimators)  51 mid-run join  52 bad profile  53 replay  55 no readers
#   58, 59 Cyclone DDS interop (tests/interop)   230 status counters (2 contacts)
#   217 dead participant (lease)   201 --speed 0 acknowledgement window (small history)
#   225 status while the source waits for a reader that never acknowledges
# 140-169: tests/security 140-149, tests/multihost 150-159, tests/install 160, benchmarks 165-166.
grindid_require_targets(tests/dds grindid-acquisition grindid-estimator)

add_executable(grindid_dds_unit_tests
  test_batches.cpp
  test_checked_helpers.cpp
  test_conversions.cpp
  test_id_checked_type.cpp
  test_pacer.cpp
  test_qos_profiles.cpp
  test_service_options.cpp
  test_source_loss_watch.cpp
  test_source_watchdog.cpp
  test_held_epoch.cpp
  test_stream_origin.cpp
  test_stream_tracker.cpp
  test_typed_pubsub.cpp
  test_wire_names.cpp)
target_link_libraries(grindid_dds_unit_tests PRIVATE
  grindid_dds grindid_acquisition_service grindid_estimator_service GTest::gtest_main)
target_compile_definitions(grindid_dds_unit_tests PRIVATE
  GRINDID_EXPECTED_QOS_FILE="${CMAKE_BINARY_DIR}/etc/grindid/qos.xml")
gtest_discover_tests(grindid_dds_unit_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 30
  PROPERTIES TIMEOUT 30)

add_executable(grindid_dds_blackbox_tests
  support/stream_collector.cpp
  test_dead_participant.cpp
  test_pipeline_blackbox.cpp)
target_include_directories(grindid_dds_blackbox_tests PRIVATE support .)
target_link_libraries(grindid_dds_blackbox_tests PRIVATE grindid_dds grindid_test_process
  grindid_sim GTest::gtest_main)
target_compile_definitions(grindid_dds_blackbox_tests PRIVATE
  GRINDID_ACQUISITION_EXE="$<TARGET_FILE:grindid-acquisition>"
  GRINDID_ESTIMATOR_EXE="$<TARGET_FILE:grindid-estimator>"
  GRINDID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(grindid_dds_blackbox_tests grindid-acquisition grindid-estimator)
gtest_discover_tests(grindid_dds_blackbox_tests TEST_PREFIX "dds.blackbox." DISCOVERY_TIMEOUT 30
  PROPERTIES TIMEOUT 60)

foreach(_exe grindid-acquisition grindid-estimator)
  add_test(NAME dds.${_exe}.help COMMAND ${_exe} --help)
endforeach()
