# The MPI transport under mpirun on this machine, with 2 and 3 ranks (more
# ranks than cores: --oversubscribe; CI runs as root: --allow-run-as-root).
if(NOT CDPM_HAVE_MPI)
  return()
endif()
add_executable(mpi_transport_test mpi_transport_test.cpp)
target_link_libraries(mpi_transport_test PRIVATE cdpm_mpi_transport)
# Open MPI's flags: Debian's MPI is Open MPI.
set(CDPM_MPIEXEC_FLAGS --allow-run-as-root --oversubscribe)
foreach(ranks 2 3)
  add_test(NAME mpi.transport.${ranks}_ranks
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${CDPM_MPIEXEC_FLAGS} ${MPIEXEC_PREFLAGS}
                   $<TARGET_FILE:mpi_transport_test> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(mpi.transport.${ranks}_ranks PROPERTIES RUN_SERIAL TRUE TIMEOUT 60 LABELS mpi)
endforeach()
