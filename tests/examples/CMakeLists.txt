# Every example and standard-library file is checked, run and compared with
# an independent reference through the `cdpm` command line, one CTest test
# per test_*.py script (see cdpm_harness.py).
if(NOT TARGET cdpm)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "no Python 3 interpreter: the example tests are not registered")
  return()
endif()

file(GLOB CDPM_EXAMPLE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(script IN LISTS CDPM_EXAMPLE_TESTS)
  get_filename_component(name ${script} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME examples.${name}
           COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE:cdpm> ${PROJECT_SOURCE_DIR})
  set_tests_properties(examples.${name} PROPERTIES
                       TIMEOUT 120
                       LABELS examples
                       ENVIRONMENT "CDPM_STDLIB=${PROJECT_SOURCE_DIR}/stdlib")
endforeach()

# The embedding example: a program using cdpm through include/cdpm/cdpm.h.
add_test(NAME examples.embedding
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/embedding_check.py
                 $<TARGET_FILE:embedding_example> ${PROJECT_SOURCE_DIR})
set_tests_properties(examples.embedding PROPERTIES TIMEOUT 120 LABELS examples
                     ENVIRONMENT "CDPM_STDLIB=${PROJECT_SOURCE_DIR}/stdlib")
