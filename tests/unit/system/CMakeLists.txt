# Applications advanced on a pool of threads. Labelled `tsan`: scripts/tsan.sh
# builds this under ThreadSanitizer too and runs what carries the label.
add_executable(system_runner_test system_runner_test.cpp)
target_link_libraries(system_runner_test PRIVATE cdpm_options cdpm_system cdpm_manager_test_support GTest::gtest_main)
gtest_discover_tests(system_runner_test PROPERTIES LABELS tsan DISCOVERY_TIMEOUT 30)
