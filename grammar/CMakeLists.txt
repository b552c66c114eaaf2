add_library(cdpm_grammar INTERFACE)
target_link_libraries(cdpm_grammar INTERFACE taocpp::pegtl cdpm_options)
cdpm_stage_headers(cdpm_grammar grammar)
