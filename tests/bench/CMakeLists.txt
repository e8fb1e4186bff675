# Google Benchmark programs (not timed tests: they are run by hand, in a Release build).
if(GRINDID_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(grindid-bench estimator_bench.cpp)
  target_include_directories(grindid-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/estimation)
  target_link_libraries(grindid-bench PRIVATE grindid_estimation benchmark::benchmark)
endif()
# Transport and DDS-Security cost on the sample topic (tests/bench/security_cost.sh runs it).
add_executable(grindid-dds-transport-bench dds_transport_bench.cpp)
target_link_libraries(grindid-dds-transport-bench PRIVATE grindid_dds grindid_app CLI11::CLI11
  spdlog::spdlog)
# Sample -> contact model latency through the estimator and grindid-advisor
# (tests/bench/feed_latency.sh runs it).
add_executable(grindid-feed-latency-bench feed_latency_bench.cpp)
target_link_libraries(grindid-feed-latency-bench PRIVATE grindid_dds CLI11::CLI11)
# Rows/s into SQLite and PostgreSQL (--local starts a private server with support/pg_server.hpp).
add_executable(grindid-store-bench store_bench.cpp)
target_include_directories(grindid-store-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(grindid-store-bench PRIVATE grindid_store CLI11::CLI11 GTest::gtest)
# The logger's writer against a bare SQLite loop of the same schema, in one run.
add_executable(grindid-logger-rows-bench logger_rows_bench.cpp)
target_include_directories(grindid-logger-rows-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(grindid-logger-rows-bench PRIVATE grindid_store CLI11::CLI11)
