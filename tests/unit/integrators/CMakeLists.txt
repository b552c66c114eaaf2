add_library(cdpm_integrator_test_support STATIC test_models.cpp integrator_harness.cpp event_models.cpp event_harness.cpp)
target_link_libraries(cdpm_integrator_test_support PUBLIC cdpm_options cdpm_integrators)

function(cdpm_integrator_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cdpm_options cdpm_integrator_test_support GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

cdpm_integrator_test(integrators_fixed_step_test fixed_step_test.cpp)
cdpm_integrator_test(integrators_adaptive_ode_test adaptive_ode_test.cpp)
cdpm_integrator_test(integrators_stiff_problems_test stiff_problems_test.cpp)
cdpm_integrator_test(integrators_dae_test dae_test.cpp)
cdpm_integrator_test(integrators_failure_test failure_test.cpp)
cdpm_integrator_test(integrators_failure_modes_test failure_modes_test.cpp)
cdpm_integrator_test(integrators_registry_test registry_test.cpp)
cdpm_integrator_test(integrators_linear_algebra_memory_test linear_algebra_memory_test.cpp)
# It checks SundialsSupport's memory failures, so it sees the SUNDIALS headers.
target_link_libraries(integrators_linear_algebra_memory_test PRIVATE cdpm_sundials)
cdpm_integrator_test(integrators_stateless_test stateless_test.cpp)
# The example's static registrar must be linked as an object, so it is compiled into the test itself.
cdpm_integrator_test(integrators_user_algorithm_test user_algorithm_test.cpp
                     ${PROJECT_SOURCE_DIR}/runtime/integrators/examples/midpoint_example.cpp)
cdpm_integrator_test(integrators_restart_test restart_test.cpp)
cdpm_integrator_test(integrators_events_test events_test.cpp)
