add_library(cdpm_parse parser.cpp module_builder.cpp recovery.cpp utf8.cpp)
target_link_libraries(cdpm_parse PUBLIC cdpm_grammar cdpm_ast cdpm_diagnostics cdpm_options)
cdpm_stage_headers(cdpm_parse compiler/parse)
