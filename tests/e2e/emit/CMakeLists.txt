# Objects from `cdpm emit --obj`, linked into C programs without the JIT.
if(NOT TARGET cdpm)
  return()
endif()
# In the sanitizer build the support library is instrumented C++, so the
# programs link the sanitizers' runtimes and the C++ one too.
set(sanitizer_link_flags "")
if(CDPM_SANITIZE)
  set(sanitizer_link_flags "-fsanitize=address,undefined -lstdc++")
endif()
add_test(NAME e2e.emit_object_links_into_c
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/emit_and_link.sh $<TARGET_FILE:cdpm> ${CMAKE_C_COMPILER}
                 ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work ${PROJECT_SOURCE_DIR}/include
                 $<TARGET_FILE:cdpm_codegen_support> "${sanitizer_link_flags}")
set_tests_properties(e2e.emit_object_links_into_c PROPERTIES TIMEOUT 60 LABELS e2e)
