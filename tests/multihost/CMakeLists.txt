# Multi-host runs on network namespaces (tests/multihost/run_multihost.sh). They need root for
# ip netns; otherwise they exit 77 and ctest reports them as skipped. Domains 150-153 (the
# allocation of 140-169 is in tests/dds/CMakeLists.txt).
find_program(SQLITE3_TOOL sqlite3)
find_program(DISCOVERY_SERVER_TOOL fast-discovery-server)
if(NOT SQLITE3_TOOL OR NOT DISCOVERY_SERVER_TOOL)
  message(FATAL_ERROR "tests/multihost needs sqlite3 and fast-discovery-server "
    "(Debian: sqlite3 fastdds-tools)")
endif()
set(_domain 150)
foreach(_scenario multicast peers server linkcut)
  add_test(NAME multihost.${_scenario}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_multihost.sh ${_scenario}
      ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_SOURCE_DIR}/tests/dds/data/short_sim.yaml
      ${CMAKE_CURRENT_SOURCE_DIR}/long_sim.yaml ${_domain})
  set_tests_properties(multihost.${_scenario} PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
    LABELS multihost)
  math(EXPR _domain "${_domain} + 1")
endforeach()
