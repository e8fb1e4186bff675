# Google Benchmark programs (not timed tests: they are run by hand, in a Release build).
if(GRINDID_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(grindid-bench estimator_bench.cpp)
  target_include_directories(grindid-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/estimation)
  target_link_libraries(grindid-bench PRIVATE grindid_estimation benchmark::benchmark)
endif()
