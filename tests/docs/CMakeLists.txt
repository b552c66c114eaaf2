find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME docs.solvers_table
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_solvers_doc.py
                 $<TARGET_FILE:cdpm> ${PROJECT_SOURCE_DIR}/docs/solvers.md)
add_test(NAME docs.options_exist
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_documented_options.py
                 $<TARGET_FILE:cdpm> ${PROJECT_SOURCE_DIR})
