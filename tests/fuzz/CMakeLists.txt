# libFuzzer targets, one per parser of outside input (built with GRINDID_BUILD_FUZZERS=ON, clang;
# run them with deploy/fuzz.sh). Seed inputs: corpus/<target>/. Each target treats the parser's
# designed error as a correct answer, so what libFuzzer reports is a crash, a sanitizer report,
# a hang or an unexpected exception.
grindid_require_targets(tests/fuzz grindid_io grindid_config grindid_netft
                        grindid_offline_service grindid_checkpoint)

function(grindid_add_fuzzer name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND GRINDID_FUZZERS ${name})
  set(GRINDID_FUZZERS ${GRINDID_FUZZERS} PARENT_SCOPE)
endfunction()

set(GRINDID_FUZZERS)
grindid_add_fuzzer(fuzz_contact_csv contact_csv_fuzzer.cpp grindid_io)
grindid_add_fuzzer(fuzz_stream_line stream_line_fuzzer.cpp grindid_io)
grindid_add_fuzzer(fuzz_netft_rdt netft_rdt_fuzzer.cpp grindid_netft)
grindid_add_fuzzer(fuzz_yaml_config yaml_config_fuzzer.cpp grindid_config grindid_offline_service)
grindid_add_fuzzer(fuzz_checkpoint_file checkpoint_file_fuzzer.cpp grindid_checkpoint)
# `cmake --build <dir> --target grindid_fuzzers` builds just these and what they need.
add_custom_target(grindid_fuzzers DEPENDS ${GRINDID_FUZZERS})
