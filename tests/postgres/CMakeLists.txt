# The PostgreSQL store against a real server: each test binary run starts one private server
# (support/pg_server.hpp) and stops it at the end, so the tests are registered as ONE ctest
# test per binary instead of one per gtest case (each would start its own server). Without the
# server binaries every test skips, saying so. DDS domains 110-113 (pg_pipeline_test.cpp).
set(_pg_executables grindid-logger grindid-report grindid-summary grindid-acquisition
  grindid-estimator)
grindid_require_targets(tests/postgres ${_pg_executables} grindid_blackbox)

add_executable(grindid_pg_tests pg_store_test.cpp pg_pipeline_test.cpp)
target_link_libraries(grindid_pg_tests PRIVATE grindid_blackbox grindid_store GTest::gtest_main)
add_dependencies(grindid_pg_tests ${_pg_executables})
add_test(NAME postgres.store_and_pipeline COMMAND grindid_pg_tests)
set_tests_properties(postgres.store_and_pipeline PROPERTIES TIMEOUT 240 LABELS "pipeline;postgres")
