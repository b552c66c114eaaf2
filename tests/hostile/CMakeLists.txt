# The hostile corpus: each input runs through the `cdpm` command line and
# must end with its stated exit code and diagnostic, within the runner's time
# and memory limits (run_hostile.py). One CTest test per input.
add_subdirectory(parse)
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "no Python 3 interpreter: the hostile-input tests are not registered")
  return()
endif()

set(runner ${CMAKE_CURRENT_SOURCE_DIR}/run_hostile.py)
# The runner enforces each case's CPU-time, wall-time and memory limits; the
# CTest timeout only backs it up, above its widest (sanitized) wall limit.
function(cdpm_add_hostile_test name)
  add_test(NAME hostile.${name} COMMAND ${Python3_EXECUTABLE} ${runner} --cdpm $<TARGET_FILE:cdpm> ${ARGN})
  set_tests_properties(hostile.${name} PROPERTIES TIMEOUT 150 LABELS hostile
                       ENVIRONMENT "CDPM_STDLIB=${PROJECT_SOURCE_DIR}/stdlib")
endfunction()

foreach(category sema limits application analysis regressions run)
  file(GLOB cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${category}/*.cdpm)
  foreach(case IN LISTS cases)
    get_filename_component(name ${case} NAME_WE)
    cdpm_add_hostile_test(${category}.${name} --case ${case})
  endforeach()
endforeach()

execute_process(COMMAND ${Python3_EXECUTABLE} -c "import generated_cases; print(';'.join(generated_cases.CASES), end='')"
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE generated_names RESULT_VARIABLE generated_status)
if(NOT generated_status EQUAL 0)
  message(FATAL_ERROR "cdpm: tests/hostile/generated_cases.py does not load")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/generated_cases.py)
foreach(name IN LISTS generated_names)
  cdpm_add_hostile_test(generated.${name} --generated ${name})
endforeach()
