# Fault injection on real-time runs of the real executables (ctest label `faults`): a process is
# killed mid-run and restarted, and the database must still hold every sample and estimate
# exactly once; every process must exit within 2 s of SIGTERM. One DDS domain per test:
#   170-172 LoggerKilledAndRestarted/seed7, seed42, seed13 (killed 1.69, 2.44, 3.45 s in)
#   173     SigtermStopsEveryProcessWhileADeadReaderHoldsUnacknowledgedData
# Range reserved for these tests: 170-179 (domain ids end at 232: Fast DDS's port arithmetic).
# Known to fail now and then (1 of 10 suite runs here), from Fast DDS's SHM transport: a logger
# SIGKILLed while holding its SHM port's mutex leaves it locked, and sends to that port block 1 s
# each until the port is declared unhealthy (the logs then show "Interprocess mutex timeout when
# locking" / "NOT Healthy"): a stop took ~3.9 s, and a logger restarted on the dead one's
# participant id (so its SHM port) received nothing. See README "QoS".
set(_faults_executables grindid-logger grindid-acquisition grindid-estimator)
grindid_require_targets(tests/faults ${_faults_executables} grindid_blackbox)

add_executable(grindid_faults_tests
  logger_restart_test.cpp
  sigterm_stop_test.cpp
  stop_timing.cpp)
target_link_libraries(grindid_faults_tests PRIVATE grindid_blackbox grindid_store
  GTest::gtest_main)
target_compile_definitions(grindid_faults_tests PRIVATE
  GRINDID_FAULTS_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
add_dependencies(grindid_faults_tests ${_faults_executables})
gtest_discover_tests(grindid_faults_tests TEST_PREFIX "faults." PROPERTIES TIMEOUT 120
  LABELS faults DISCOVERY_TIMEOUT 30)
