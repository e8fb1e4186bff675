# With GRINDID_BUILD_FUZZERS every target is compiled with libFuzzer's coverage instrumentation
# and AddressSanitizer + UndefinedBehaviorSanitizer, so the parsers and everything they call
# report memory errors and undefined behaviour where they happen. Undefined behaviour aborts
# (-fno-sanitize-recover) so libFuzzer keeps the input. Only the fuzzers link libFuzzer's main
# (tests/fuzz); the executables of the project stay ordinary programs.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "GRINDID_BUILD_FUZZERS=ON needs clang (libFuzzer), but the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a separate build folder with "
    "-DCMAKE_CXX_COMPILER=clang++-14 (deploy/fuzz.sh does), or leave GRINDID_BUILD_FUZZERS off.")
endif()
set(GRINDID_FUZZ_SANITIZERS "address,undefined")
add_compile_options(-fsanitize=fuzzer-no-link,${GRINDID_FUZZ_SANITIZERS}
                    -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=${GRINDID_FUZZ_SANITIZERS})
