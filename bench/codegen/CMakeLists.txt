if(NOT TARGET cdpm_sema OR NOT TARGET cdpm_analysis)
  return()
endif()

add_library(cdpm_bench_codegen_models STATIC bench_models.cpp)
target_link_libraries(cdpm_bench_codegen_models PUBLIC cdpm_options cdpm_jit cdpm_analysis cdpm_sema fmt::fmt)

# The hand-written baseline is compiled at -O2, whatever the build type.
add_library(cdpm_bench_handwritten STATIC handwritten_models.cpp)
target_link_libraries(cdpm_bench_handwritten PUBLIC cdpm_options)
target_compile_options(cdpm_bench_handwritten PRIVATE -O2)

add_executable(codegen_evaluation_bench evaluation_bench.cpp)
target_link_libraries(codegen_evaluation_bench PRIVATE cdpm_bench_codegen_models cdpm_bench_handwritten
                      benchmark::benchmark)

add_executable(codegen_compile_time_bench compile_time_bench.cpp)
target_link_libraries(codegen_compile_time_bench PRIVATE cdpm_bench_codegen_models benchmark::benchmark)

# Rosenbrock4 and CvodeBDF through an algebraic loop: generated Jacobian against finite differences.
add_executable(codegen_loop_jacobian_bench loop_jacobian_bench.cpp
               ${PROJECT_SOURCE_DIR}/tests/unit/integrators/integrator_harness.cpp)
target_link_libraries(codegen_loop_jacobian_bench PRIVATE cdpm_options cdpm_jit cdpm_analysis cdpm_sema
                      cdpm_integrators fmt::fmt benchmark::benchmark)
