add_executable(sema_tests
  sema_test_support.cpp
  suggest_test.cpp
  resolve_model_test.cpp
  arrays_test.cpp
  functions_test.cpp
  imports_test.cpp
  applications_test.cpp
  diagnostics_test.cpp
  events_test.cpp)
target_link_libraries(sema_tests PRIVATE cdpm_options cdpm_sema GTest::gtest_main GTest::gmock)
gtest_discover_tests(sema_tests)
