# The loop solver that generated code calls; plain C++, also linked by
# programs that use an object from `cdpm emit --obj`.
add_library(cdpm_codegen_support STATIC dense_solve.cpp)
target_link_libraries(cdpm_codegen_support PUBLIC cdpm_options cdpm_runtime_model)

add_library(cdpm_codegen
  model_plan.cpp
  reroll.cpp
  ir_emitter.cpp
  work_layout.cpp)
target_link_libraries(cdpm_codegen PUBLIC cdpm_options cdpm_ir cdpm_symbolic cdpm_analysis cdpm_runtime_model
                                           cdpm_codegen_support cdpm_llvm)
cdpm_stage_headers(cdpm_codegen_support compiler/codegen)
cdpm_stage_headers(cdpm_codegen compiler/codegen)
