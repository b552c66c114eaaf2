# The syntax tree: header only, written by parse and read by sema.
add_library(cdpm_ast INTERFACE)
target_link_libraries(cdpm_ast INTERFACE cdpm_options cdpm_diagnostics)
cdpm_stage_headers(cdpm_ast compiler/ast)
