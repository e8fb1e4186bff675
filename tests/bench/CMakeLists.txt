# Google Benchmark programs (not timed tests: they are run by hand, in a Release build).
if(GRINDID_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(grindid-bench estimator_bench.cpp)
  target_include_directories(grindid-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/estimation)
  target_link_libraries(grindid-bench PRIVATE grindid_estimation benchmark::benchmark)
endif()
# The bare transport on the sample topic: one sample, batches, asynchronous, data-sharing per write
# (tests/bench/pipeline.sh), and DDS-Security's cost (tests/bench/security_cost.sh).
add_executable(grindid-dds-transport-bench dds_transport_bench.cpp)
target_link_libraries(grindid-dds-transport-bench PRIVATE grindid_dds grindid_app CLI11::CLI11
  spdlog::spdlog)
# Sample -> contact model latency through the estimator and grindid-advisor
# (tests/bench/feed_latency.sh runs it).
add_executable(grindid-feed-latency-bench feed_latency_bench.cpp)
target_link_libraries(grindid-feed-latency-bench PRIVATE grindid_dds CLI11::CLI11)
# Sample -> estimate latency through the estimators (tests/bench/pipeline.sh runs it).
add_executable(grindid-estimate-latency-bench estimate_latency_bench.cpp)
target_link_libraries(grindid-estimate-latency-bench PRIVATE grindid_dds grindid_app CLI11::CLI11)
# Rows/s into SQLite and PostgreSQL (--local starts a private server with support/pg_server.hpp),
# and a bare SQLite insert loop of the same schema (--bare-sqlite).
add_executable(grindid-store-bench store_bench.cpp bare_sqlite_loop.cpp)
target_include_directories(grindid-store-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(grindid-store-bench PRIVATE grindid_store CLI11::CLI11 GTest::gtest)
# tests/bench/pipeline.sh on the short simulation, its smoke subset (--quick), so the script does
# not rot: it fails when a part fails to run or loses a sample. Domain 208 (pipeline.sh's range:
# 207-216; 207 is its default for runs by hand).
add_test(NAME bench.pipeline_script_smoke
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.sh ${CMAKE_BINARY_DIR} --quick --runs 1
    --sim ${PROJECT_SOURCE_DIR}/tests/pipeline/configs/short_sim.yaml --latency-s 1 --rows 3000
    --domain 208)
set_tests_properties(bench.pipeline_script_smoke PROPERTIES TIMEOUT 60)
# tests/bench/scale.sh on 2 cells for 2 s (the scale benchmark is 20 cells for 30 s, by hand), so
# the script does not rot: it fails when a part fails to run or loses a row. Domain 231 (scale.sh's
# range: 230-232; 230 is its default for runs by hand).
add_test(NAME bench.scale_script_smoke
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scale.sh ${CMAKE_BINARY_DIR} --cells 2 --seconds 2
    --domain 231)
set_tests_properties(bench.scale_script_smoke PROPERTIES TIMEOUT 60)
