add_library(cdpm_analysis
  analyse.cpp
  start_guesses.cpp
  dae_check.cpp
  dependency_graph.cpp
  explain_loops.cpp
  linearity.cpp
  loop_plan.cpp
  loop_report.cpp
  matching.cpp
  node_names.cpp
  residual_form.cpp
  strongly_connected.cpp
  structure.cpp)
target_link_libraries(cdpm_analysis PUBLIC cdpm_options cdpm_ir cdpm_symbolic cdpm_diagnostics)
cdpm_stage_headers(cdpm_analysis compiler/analysis)
