add_executable(analysis_unit_tests
  model_builder.cpp
  graph_algorithms_test.cpp
  linearity_test.cpp
  loops_test.cpp
  dae_test.cpp
  index_reduction_test.cpp
  dae_ode_form_test.cpp
  pendulum_test.cpp
  transform_test.cpp
  zero_crossings_test.cpp)
target_link_libraries(analysis_unit_tests PRIVATE cdpm_options cdpm_analysis GTest::gtest_main GTest::gmock)
gtest_discover_tests(analysis_unit_tests)
