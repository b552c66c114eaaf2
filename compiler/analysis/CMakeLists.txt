add_library(cdpm_analysis
  analyse.cpp
  start_guesses.cpp
  dae_check.cpp
  dae_ode_form.cpp
  dependency_graph.cpp
  dummy_derivatives.cpp
  explain_loops.cpp
  incidence.cpp
  index_reduction.cpp
  linearity.cpp
  loop_plan.cpp
  loop_report.cpp
  matching.cpp
  node_names.cpp
  pantelides.cpp
  residual_form.cpp
  start_values.cpp
  strongly_connected.cpp
  structure.cpp
  zero_crossings.cpp)
target_link_libraries(cdpm_analysis PUBLIC cdpm_options cdpm_ir cdpm_symbolic cdpm_diagnostics cdpm_runtime_model)
cdpm_stage_headers(cdpm_analysis compiler/analysis)
