# Cross-vendor check: a Cyclone DDS C subscriber, its types compiled by Cyclone's idlc from the
# same idl/grindid.idl, receives grindid-acquisition's (Fast DDS) samples. Domain 58 (the
# allocation of the DDS suite is in tests/dds/CMakeLists.txt).
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND OR NOT TARGET grindid-acquisition)
  message(STATUS "tests/interop skipped: Cyclone DDS or grindid-acquisition not available")
  return()
endif()
find_program(FASTDDS_TOOL fastdds REQUIRED)
enable_language(C)

# NO_TYPE_INFO: like the Fast DDS side (no -typeobject), match on type names only.
idlc_generate(TARGET grindid_cyclone_types FILES ${GRINDID_IDL_FILE} NO_TYPE_INFO)
add_executable(grindid_cyclone_subscriber cyclone_subscriber.c)
target_link_libraries(grindid_cyclone_subscriber PRIVATE grindid_cyclone_types CycloneDDS::ddsc)

add_test(NAME interop.cyclone_receives_fastdds_samples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.sh
    $<TARGET_FILE:grindid-acquisition> $<TARGET_FILE:grindid_cyclone_subscriber>
    ${CMAKE_SOURCE_DIR}/tests/dds/data/short_sim.yaml 58 ${FASTDDS_TOOL})
set_tests_properties(interop.cyclone_receives_fastdds_samples PROPERTIES TIMEOUT 60)
