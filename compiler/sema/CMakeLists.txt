add_library(cdpm_sema
  application_resolver.cpp
  builtins.cpp
  expr_lowering.cpp
  follow_on_errors.cpp
  function_checks.cpp
  global_scope.cpp
  load_program.cpp
  model_resolver.cpp
  model_scope.cpp
  parameter_order.cpp
  resolve_program.cpp
  signal_ends.cpp
  suggest.cpp
  system_resolver.cpp
  when_checks.cpp)
target_link_libraries(cdpm_sema PUBLIC cdpm_options cdpm_ast cdpm_ir cdpm_diagnostics PRIVATE cdpm_parse cdpm_catalogue)
target_compile_definitions(cdpm_sema PRIVATE CDPM_STDLIB_DIR="${CDPM_STDLIB_DIR}")
cdpm_stage_headers(cdpm_sema compiler/sema)
