# Fault injection on real-time runs of the real executables (ctest label `faults`): a process is
# killed mid-run and restarted, and the database must still hold every sample and estimate
# exactly once; every process must exit within 2 s of SIGTERM. One DDS domain per test:
#   170-172 LoggerKilledAndRestarted/seed7, seed42, seed13 (killed 1.69, 2.44, 3.45 s in)
#   173     SigtermStopsEveryProcessWhileADeadReaderHoldsUnacknowledgedData
# Range reserved for these tests: 170-179 (domain ids end at 232: Fast DDS's port arithmetic).
# Known to fail now and then (2 of 33 logger restarts here), from Fast DDS 2.9's SHM transport:
# a logger SIGKILLed while holding its SHM port's mutex leaves it locked; sends to that port
# block 1 s each until the writers mark it unhealthy ("Interprocess mutex timeout when locking",
# "NOT Healthy"), and as they never reopen it, a logger restarted on the dead one's participant
# id (so that port) receives nothing. A stop then took ~3.9 s. See README "QoS".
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
