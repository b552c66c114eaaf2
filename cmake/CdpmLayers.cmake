# Each stage's headers are visible only to the targets that link its library.
# A stage's include interface is a folder in the build tree that holds its
# source folder alone, as a symbolic link at the same relative path, so
# `#include "compiler/codegen/ir_emitter.h"` compiles in codegen and in what
# links cdpm_codegen, and nowhere else. The order of the stages is checked by
# scripts/check_layers.py. Tests and benchmarks see the whole tree.
function(cdpm_stage_headers target folder)
  set(interface "${CMAKE_BINARY_DIR}/stage_headers/${target}")
  get_filename_component(parent "${interface}/${folder}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${interface}/${folder}" SYMBOLIC)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE "${interface}")
  elseif(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE "${interface}")
  else()
    target_include_directories(${target} PUBLIC "${interface}")
  endif()
endfunction()
