# Fault injection on real-time runs of the real executables (ctest label `faults`): a process is
# killed mid-run and restarted, and the database must still hold every sample and estimate
# exactly once; every process must exit within 2 s of SIGTERM. One DDS domain per test:
#   170-172 LoggerKilledAndRestarted/seed7, seed42, seed13 (killed 1.69, 2.44, 3.45 s in)
#   173     SigtermStopsEveryProcessWhileADeadReaderHoldsUnacknowledgedData
#   177     AHostilePublisherCanNeitherForgeRowsNorEndTheStream
#   178-180 EstimatorKilledAndRestarted/seed7, seed42, seed13
#   181-183 AcquisitionKilledAndRestarted/seed7, seed42, seed13
#   200     AReaderThatNeverAcknowledgesDoesNotHoldTheSourceHostage
#   122     AReaderJoiningAFullHistoryDoesNotCutTheWriterOffFromTheOthers
# Range reserved for these tests: 170-186, 200-204 and 120-129 (domain ids end at 232: Fast DDS's
# port arithmetic); 184 is tests/pipeline's, 185-186 are free.
# The suite runs on UDP loopback (GRINDID_SHARED_MEMORY=false in every process it starts). With
# Fast DDS 2.9's SHM transport a logger restarted after a SIGKILL received nothing at all in 2 of
# 33 restarts, then 2 of 21 more: the dead logger held its SHM port's mutex, the writers marked
# that port unhealthy, and the restarted logger, which takes the dead one's participant id and so
# that port, matched every writer but got no data ("SHM Port ... failure: the port is marked as
# not ok!"). On UDP: 21 of 21 restarts lost nothing. See README "QoS".
set(_faults_executables grindid-logger grindid-acquisition grindid-estimator grindid-offline)
grindid_require_targets(tests/faults ${_faults_executables} grindid_blackbox)

add_executable(grindid_faults_tests
  acquisition_kill_test.cpp
  estimator_kill_test.cpp
  history_burst_test.cpp
  hostile_publisher_test.cpp
  kill_restart_fixture.cpp
  logger_restart_test.cpp
  paced_feeder.cpp
  pause_checks.cpp
  reader_hostage_test.cpp
  sigterm_stop_test.cpp
  stop_timing.cpp)
target_link_libraries(grindid_faults_tests PRIVATE grindid_blackbox grindid_dds grindid_store
  GTest::gtest_main)
target_compile_definitions(grindid_faults_tests PRIVATE
  GRINDID_FAULTS_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
add_dependencies(grindid_faults_tests ${_faults_executables})
gtest_discover_tests(grindid_faults_tests TEST_PREFIX "faults." PROPERTIES TIMEOUT 120
  LABELS faults ENVIRONMENT "GRINDID_SHARED_MEMORY=false" DISCOVERY_TIMEOUT 30)
