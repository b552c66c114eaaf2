# End-to-end tests: each test_*.py drives the `cdpm` binary and compares its
# results with solutions known independently (analytic or hand-solved).
add_subdirectory(emit)

if(NOT TARGET cdpm)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "no Python 3 interpreter: the end-to-end tests are not registered")
  return()
endif()

file(GLOB CDPM_E2E_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(script IN LISTS CDPM_E2E_TESTS)
  get_filename_component(name ${script} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME e2e.${name} COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE:cdpm>)
  set_tests_properties(e2e.${name} PROPERTIES TIMEOUT 120 LABELS e2e
                       ENVIRONMENT "CDPM_STDLIB=${PROJECT_SOURCE_DIR}/stdlib")
endforeach()
