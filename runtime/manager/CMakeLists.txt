add_library(cdpm_manager
  event_handler.cpp
  realtime_pacer.cpp
  run_statistics.cpp
  simulator_manager.cpp
  state_selection.cpp
  time_grid.cpp)
target_link_libraries(cdpm_manager PUBLIC cdpm_options cdpm_refusal cdpm_integrators cdpm_runtime_model fmt::fmt)
cdpm_stage_headers(cdpm_manager runtime/manager)
