add_library(cdpm_system
  in_process_transport.cpp
  system_runner.cpp
  wire.cpp
  worker_pool.cpp)
target_link_libraries(cdpm_system PUBLIC cdpm_options cdpm_manager fmt::fmt Threads::Threads)
cdpm_stage_headers(cdpm_system runtime/system)

# The MPI transport is a target of its own (cmake/CdpmMpi.cmake): only what runs a system across ranks links MPI.
cdpm_add_mpi_transport()
