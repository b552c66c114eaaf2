# From a loaded program to a run: the target, its algorithms, its compiled
# components and the linked plan the SimulatorManager runs; and the embedding
# API of include/cdpm/cdpm.h on top of them.
add_library(cdpm_link
  algorithm_choice.cpp
  compile_components.cpp
  embedding.cpp
  component_analysis.cpp
  link_application.cpp
  link_system.cpp
  refusal_diagnostic.cpp
  run_target.cpp)
target_link_libraries(cdpm_link PUBLIC cdpm_options cdpm_ir cdpm_diagnostics cdpm_refusal cdpm_analysis cdpm_manager cdpm_output
                                cdpm_system
                                PRIVATE cdpm_sema cdpm_jit cdpm_integrators)
# What a program outside the tree links to use include/cdpm/cdpm.h.
add_library(cdpm::cdpm ALIAS cdpm_link)
cdpm_stage_headers(cdpm_link compiler/link)
