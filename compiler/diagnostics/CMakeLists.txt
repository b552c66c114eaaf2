add_library(cdpm_diagnostics source_manager.cpp diagnostic_kinds.cpp diagnostics.cpp render.cpp)
target_link_libraries(cdpm_diagnostics PUBLIC cdpm_options fmt::fmt nlohmann_json::nlohmann_json)
cdpm_stage_headers(cdpm_diagnostics compiler/diagnostics)
