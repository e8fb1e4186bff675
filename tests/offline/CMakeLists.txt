grindid_require_targets(tests/offline grindid_offline_service)

# Starts the real executable on simulated files.
add_executable(grindid_offline_blackbox_tests offline_blackbox_test.cpp)
target_link_libraries(grindid_offline_blackbox_tests PRIVATE GTest::gtest_main)
target_compile_definitions(grindid_offline_blackbox_tests PRIVATE
  GRINDID_OFFLINE_EXE="$<TARGET_FILE:grindid-offline>"
  GRINDID_CONFIG_DIR="${GRINDID_CONFIG_DIR}")
add_dependencies(grindid_offline_blackbox_tests grindid-offline)
gtest_discover_tests(grindid_offline_blackbox_tests)

# The issue-2 bar: every estimator of configs/offline.yaml on the simulated cell, n = 1 and 1.5.
add_executable(grindid_bar_test bar_test.cpp)
target_link_libraries(grindid_bar_test PRIVATE grindid_offline_service GTest::gtest_main)
target_compile_definitions(grindid_bar_test PRIVATE GRINDID_CONFIG_DIR="${GRINDID_CONFIG_DIR}")
gtest_discover_tests(grindid_bar_test)

# The same bar on raw rig recordings (flexible-manipulator simulation, raw sensor channels,
# configs/offline-rig.yaml's input on configs/offline.yaml).
add_executable(grindid_raw_rig_bar_test raw_rig_bar_test.cpp)
target_link_libraries(grindid_raw_rig_bar_test PRIVATE grindid_offline_service GTest::gtest_main)
target_compile_definitions(grindid_raw_rig_bar_test PRIVATE
  GRINDID_CONFIG_DIR="${GRINDID_CONFIG_DIR}")
gtest_discover_tests(grindid_raw_rig_bar_test)

# The estimation bar on held-out recordings (another cell, mm units), configs/offline.yaml.
add_executable(grindid_held_out_bar_test held_out_bar_test.cpp)
target_link_libraries(grindid_held_out_bar_test PRIVATE grindid_offline_service GTest::gtest_main)
target_compile_definitions(grindid_held_out_bar_test PRIVATE
  GRINDID_CONFIG_DIR="${GRINDID_CONFIG_DIR}")
gtest_discover_tests(grindid_held_out_bar_test)
