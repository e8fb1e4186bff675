# DDS-Security end to end (deploy/security/setup.sh, --security on every service). Domain 140
# (range 140-169 belongs to tests/security and tests/multihost: 140-149 security, 150-169
# multihost). Needs the Cyclone DDS programs of tests/interop as the stranger on the network.
if(NOT TARGET grindid_cyclone_subscriber)
  message(WARNING "tests/security not built: it needs the Cyclone DDS programs of tests/interop")
  return()
endif()
find_program(SQLITE3_TOOL sqlite3)
if(NOT SQLITE3_TOOL)
  message(FATAL_ERROR "tests/security needs the sqlite3 command line tool (Debian: sqlite3)")
endif()

add_test(NAME security.secure_pipeline_and_strangers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_secure_pipeline.sh
    ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_SOURCE_DIR}/deploy/security/setup.sh
    $<TARGET_FILE:grindid_cyclone_subscriber> $<TARGET_FILE:grindid_cyclone_publisher>
    ${CMAKE_SOURCE_DIR}/tests/dds/data/short_sim.yaml 140)
set_tests_properties(security.secure_pipeline_and_strangers PROPERTIES TIMEOUT 300 LABELS security)
