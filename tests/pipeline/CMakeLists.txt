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
#   70 InRealTimeASkippedRunIsRecordedAsFewRowsNotOnePerSample
#   187 AKilledEstimatorResumesFromItsCheckpointAndMissesNothing
#   188 ADamagedCheckpointIsReportedAndTheEstimatorStartsFresh
# Range reserved for these tests: 60-79, and (outside it)
#   218 SigkillToTheAcquisitionIsNoticedRecordedAndEndsTheEstimator
#   190 ALiveSourceRestartedUnderItsIdIsASecondStreamAndIsAnsweredAfresh
#   191 TheSameRecordingReplayedTwiceIsStoredOnce
#   184 AnExportOfARecordedStreamReplaysAsThatStream
#   192 StartupFailure.IdsLongerThanTheWireCarriesAreRefusedNamingTheirKey
#   194 ASourceRestartedBeforeItsKilledPredecessorIsDroppedLosesNothing
#   195 TheAdvisorAdvisesThePowersAbove2000WAndFeedsAValidModelAfterEachOnset
set(_pipeline_executables grindid-logger grindid-launch grindid-summary grindid-acquisition
  grindid-estimator grindid-offline grindid-advisor)
grindid_require_targets(tests/pipeline ${_pipeline_executables} grindid_blackbox)

add_executable(grindid_pipeline_tests
  recording_test.cpp
  replay_equality_test.cpp
  late_estimator_test.cpp
  logger_stop_test.cpp
  source_loss_test.cpp
  launch_test.cpp
  estimator_restart_test.cpp
  startup_failure_test.cpp
  stream_epoch_test.cpp
  advisor_test.cpp)
# The fixture (PipelineTest, Process, db_checks) is tests/blackbox's grindid_blackbox.
target_link_libraries(grindid_pipeline_tests PRIVATE grindid_blackbox grindid_checkpoint grindid_process grindid_store
  grindid_config grindid_sim grindid_io grindid_estimation grindid_dds GTest::gtest_main)
target_compile_definitions(grindid_pipeline_tests PRIVATE
  GRINDID_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
# The tests run the executables, so they must be built first.
add_dependencies(grindid_pipeline_tests ${_pipeline_executables})
gtest_discover_tests(grindid_pipeline_tests PROPERTIES TIMEOUT 120 LABELS pipeline
  DISCOVERY_TIMEOUT 30)
