# libFuzzer targets: only with -DCDPM_BUILD_FUZZERS=ON and clang
# (scripts/sanitized_build.sh configures such a build in build-sanitize).
if(NOT CDPM_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "cdpm: CDPM_BUILD_FUZZERS needs clang (CC=clang-14 CXX=clang++-14)")
endif()

# Every cdpm library gets coverage instrumentation and the sanitizers, so
# that the fuzzers are guided through the whole compiler.
target_compile_options(cdpm_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                              -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(cdpm_options INTERFACE -fsanitize=address,undefined)

add_library(cdpm_fuzz_input STATIC fuzz_input.cpp)
target_link_libraries(cdpm_fuzz_input PUBLIC cdpm_options)

function(cdpm_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE cdpm_options cdpm_fuzz_input ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

cdpm_add_fuzzer(parse_fuzzer cdpm_parse)
cdpm_add_fuzzer(check_fuzzer cdpm_sema cdpm_analysis)
cdpm_add_fuzzer(codegen_fuzzer cdpm_sema cdpm_analysis cdpm_jit cdpm_runtime_model)
add_custom_target(cdpm_fuzzers DEPENDS parse_fuzzer check_fuzzer codegen_fuzzer)

# Every checked-in input, the fuzzers' finds among them, runs once through
# each target: a crash found once stays fixed. They run with the sanitizer
# options of scripts/sanitizer_env.sh, under scripts/sanitize.sh or not.
file(GLOB_RECURSE cdpm_fuzz_replay_inputs CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/tests/hostile/*.cdpm ${PROJECT_SOURCE_DIR}/examples/*.cdpm ${PROJECT_SOURCE_DIR}/stdlib/*.cdpm)
# Inputs that import a device test the loader's read limit, which the
# hostile-input tests cover; here they would only stop the replay.
list(FILTER cdpm_fuzz_replay_inputs EXCLUDE REGEX "endless_device")
foreach(fuzzer parse_fuzzer check_fuzzer codegen_fuzzer)
  add_test(NAME fuzz.${fuzzer}.replay
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/sanitizer_env.sh $<TARGET_FILE:${fuzzer}> -timeout=10
                   ${cdpm_fuzz_replay_inputs})
  set_tests_properties(fuzz.${fuzzer}.replay PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
