add_library(cdpm_manager_test_support STATIC hand_models.cpp pendulum_models.cpp)
target_link_libraries(cdpm_manager_test_support PUBLIC cdpm_options cdpm_manager)

function(cdpm_manager_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cdpm_options cdpm_manager_test_support cdpm_output cdpm_link GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

cdpm_manager_test(manager_time_grid_test time_grid_test.cpp)
cdpm_manager_test(manager_simulator_test simulator_manager_test.cpp)
cdpm_manager_test(manager_csv_writer_test csv_writer_test.cpp)
cdpm_manager_test(manager_state_choice_test state_choice_test.cpp)
cdpm_manager_test(manager_state_selection_test state_selection_test.cpp)
