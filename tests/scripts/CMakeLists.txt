# Tests of the project's own scripts, run against this build.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME scripts.quickstart_builds_only_cdpm
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_quickstart.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(scripts.quickstart_builds_only_cdpm PROPERTIES TIMEOUT 300)
add_test(NAME scripts.layering
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME scripts.layering_check_finds_problems
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_layers.py ${PROJECT_SOURCE_DIR})
