# How the runtime refuses a request (refusal.def): headers only, below every runtime stage.
add_library(cdpm_refusal INTERFACE)
cdpm_stage_headers(cdpm_refusal runtime/refusal)
