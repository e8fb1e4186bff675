# Blackbox tests: the real executables on the short simulation, one DDS domain per test so they
# may run in parallel (ctest -j) without hearing each other. Domains (keep them unique):
#   60 FullRunRecordsEverySampleOnceAndEveryEstimate      (a) (b)
#   61 AStreamRecordedTwiceIsStoredOnceAndTheDuplicatesCounted
#   62 ReplayThroughDdsGivesTheOfflineEstimates            (c)
#   63 ASecondEstimatorStartedMidRunJoinsAndPublishes      (d)
#   64 SigtermToTheLoggerMidRunLeavesAConsistentDatabase   (e)
#   65 SigkillToTheLoggerKeepsTheCommittedBatches
#   66 LaunchRunsTheShortDemoToItsEndAndPrintsTheSummary
#   67 CtrlCToTheLauncherStopsEveryProcessAndClosesTheRun
#   68, 69 StartupFailure.* (fail before any DDS traffic)
# Range reserved for these tests: 60-79, and
#   218 SigkillToTheAcquisitionIsNoticedRecordedAndEndsTheEstimator
set(_pipeline_executables grindid-logger grindid-launch grindid-summary grindid-acquisition
  grindid-estimator grindid-offline)
grindid_require_targets(tests/pipeline ${_pipeline_executables})

add_executable(grindid_pipeline_tests
  process.cpp
  pipeline_fixture.cpp
  db_checks.cpp
  recording_test.cpp
  replay_equality_test.cpp
  late_estimator_test.cpp
  logger_stop_test.cpp
  source_loss_test.cpp
  launch_test.cpp
  startup_failure_test.cpp)
target_link_libraries(grindid_pipeline_tests PRIVATE grindid_process grindid_store grindid_config grindid_sim
  grindid_io grindid_estimation GTest::gtest_main)
target_compile_definitions(grindid_pipeline_tests PRIVATE
  GRINDID_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  GRINDID_PIPELINE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
# The tests run the executables, so they must be built first.
add_dependencies(grindid_pipeline_tests ${_pipeline_executables})
gtest_discover_tests(grindid_pipeline_tests PROPERTIES TIMEOUT 120 LABELS pipeline
  DISCOVERY_TIMEOUT 30)
