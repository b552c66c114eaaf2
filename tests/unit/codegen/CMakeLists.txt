add_library(cdpm_codegen_test_support reference_evaluator.cpp model_builder.cpp)
target_link_libraries(cdpm_codegen_test_support PUBLIC cdpm_options cdpm_ir)

add_executable(codegen_tests evaluate_test.cpp jacobian_test.cpp loop_test.cpp newton_test.cpp loop_jacobian_test.cpp frontend_test.cpp reroll_test.cpp
                             jit_session_test.cpp events_test.cpp)
target_link_libraries(codegen_tests PRIVATE cdpm_options cdpm_jit cdpm_codegen_test_support GTest::gtest_main)
gtest_discover_tests(codegen_tests)
target_link_libraries(codegen_tests PRIVATE cdpm_analysis cdpm_sema)
