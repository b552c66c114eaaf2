# Tests of the project's own scripts, run against this build.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME scripts.quickstart_builds_only_cdpm
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_quickstart.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(scripts.quickstart_builds_only_cdpm PROPERTIES TIMEOUT 300)
