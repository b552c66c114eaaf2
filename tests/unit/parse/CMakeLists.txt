add_executable(parse_tests
  parse_test_support.cpp
  grammar_analyze_test.cpp
  expressions_test.cpp
  declarations_test.cpp
  recovery_test.cpp
  events_test.cpp)
target_link_libraries(parse_tests PRIVATE cdpm_options cdpm_parse GTest::gtest_main)
gtest_discover_tests(parse_tests)
