add_executable(link_tests link_application_test.cpp events_link_test.cpp)
target_link_libraries(link_tests PRIVATE cdpm_options cdpm_link GTest::gtest_main GTest::gmock)
gtest_discover_tests(link_tests DISCOVERY_TIMEOUT 30)
