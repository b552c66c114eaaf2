add_library(cdpm_ir expr_graph.cpp expression_walk.cpp)
target_link_libraries(cdpm_ir PUBLIC cdpm_options cdpm_diagnostics)
cdpm_stage_headers(cdpm_ir compiler/ir)
