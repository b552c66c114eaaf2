# Generated code on several threads at once. Labelled `tsan`: scripts/tsan.sh
# builds this alone under ThreadSanitizer and runs what carries the label.
add_executable(threads_test two_instances_test.cpp)
target_link_libraries(threads_test PRIVATE cdpm_options cdpm_jit cdpm_analysis cdpm_codegen_test_support
                                           cdpm_integrators GTest::gtest_main Threads::Threads)
gtest_discover_tests(threads_test PROPERTIES LABELS tsan DISCOVERY_TIMEOUT 30)
