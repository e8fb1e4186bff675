# Cross-vendor checks with Cyclone DDS C programs whose types are compiled by Cyclone's idlc from
# the same idl/grindid.idl:
#   58  a Cyclone subscriber receives grindid-acquisition's (Fast DDS) samples
#   59  a Cyclone publisher's samples are estimated and logged by grindid
# (the allocation of the DDS suite is in tests/dds/CMakeLists.txt). The two programs also play
# the participant without credentials in tests/security.
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  message(WARNING "Cyclone DDS (cyclonedds-dev) not found: the interop and security tests are "
    "not built (deploy/common.sh installs it)")
  return()
endif()
find_program(FASTDDS_TOOL fastdds REQUIRED)
enable_language(C)

# NO_TYPE_INFO: like the Fast DDS side (no -typeobject), match on type names only.
idlc_generate(TARGET grindid_cyclone_types FILES ${GRINDID_IDL_FILE} NO_TYPE_INFO)
add_executable(grindid_cyclone_subscriber cyclone_subscriber.c)
target_link_libraries(grindid_cyclone_subscriber PRIVATE grindid_cyclone_types CycloneDDS::ddsc)
add_executable(grindid_cyclone_publisher cyclone_publisher.c)
target_link_libraries(grindid_cyclone_publisher PRIVATE grindid_cyclone_types CycloneDDS::ddsc m)

add_test(NAME interop.cyclone_receives_fastdds_samples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.sh
    $<TARGET_FILE:grindid-acquisition> $<TARGET_FILE:grindid_cyclone_subscriber>
    ${CMAKE_SOURCE_DIR}/tests/dds/data/short_sim.yaml 58 ${FASTDDS_TOOL})
set_tests_properties(interop.cyclone_receives_fastdds_samples PROPERTIES TIMEOUT 60)

add_test(NAME interop.cyclone_samples_are_estimated_and_logged
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_cyclone_source.sh
    ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} $<TARGET_FILE:grindid_cyclone_publisher> 59)
set_tests_properties(interop.cyclone_samples_are_estimated_and_logged PROPERTIES TIMEOUT 60)
