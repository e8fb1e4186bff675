# Shared test helpers with a source file (the header-only ones are included as
# "support/<name>.hpp" directly): LoggedProcess, the one wrapper the blackbox, dds and
# acquisition suites start programs with.
find_program(FASTDDS_TOOL fastdds REQUIRED)
add_library(grindid_test_process STATIC logged_process.cpp)
target_include_directories(grindid_test_process PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(grindid_test_process PUBLIC grindid_process)
target_compile_definitions(grindid_test_process PRIVATE GRINDID_FASTDDS_TOOL="${FASTDDS_TOOL}")
