cmake_minimum_required(VERSION 3.20)
project(grindid VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GRINDID_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRINDID_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GRINDID_WERROR "Treat compiler warnings as errors" OFF)
# libFuzzer targets of the parsers (tests/fuzz, run by deploy/fuzz.sh). Needs clang: the whole
# project is then built with coverage instrumentation and ASan + UBSan, so only for fuzzing.
option(GRINDID_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)

add_compile_options(-Wall -Wextra)
if(GRINDID_WERROR)
  add_compile_options(-Werror)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GrindidRequire)
if(GRINDID_BUILD_FUZZERS)
  include(GrindidFuzzing)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# Executables land in one folder so tests and scripts find them by name.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(GRINDID_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/configs)

if(GRINDID_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(services)
include(GrindidInstall)
include(GrindidPackage)
if(GRINDID_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GRINDID_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
