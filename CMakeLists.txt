cmake_minimum_required(VERSION 3.25)
project(cdpm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CDPM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CDPM_BUILD_TESTS "Build the test suite" ON)
option(CDPM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(CDPM_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CdpmDependencies)
include(CdpmWarnings)
include(CdpmLayers)

set(CDPM_STDLIB_DIR "${CMAKE_CURRENT_SOURCE_DIR}/stdlib" CACHE PATH "Where std/... imports resolve")

add_subdirectory(grammar)
add_subdirectory(runtime)
add_subdirectory(compiler)
add_subdirectory(stdlib)
add_subdirectory(examples)


if(CDPM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CDPM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
