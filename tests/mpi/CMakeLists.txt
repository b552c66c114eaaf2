# The start-up calls, in every build; the MPI transport under mpirun on this
# machine with 2 and 3 ranks, when MPI is built.
add_executable(mpi_startup_test mpi_startup_test.cpp)
target_link_libraries(mpi_startup_test PRIVATE cdpm_mpi_transport GTest::gtest_main)
target_compile_definitions(mpi_startup_test PRIVATE CDPM_HAVE_MPI=${CDPM_HAVE_MPI})
gtest_discover_tests(mpi_startup_test TEST_PREFIX mpi.)

if(NOT CDPM_HAVE_MPI)
  return()
endif()
add_executable(mpi_transport_test mpi_transport_test.cpp)
target_link_libraries(mpi_transport_test PRIVATE cdpm_mpi_transport)
# Open MPI's flags (Debian's MPI is Open MPI): more ranks than cores, and CI
# runs as root.
set(CDPM_MPIEXEC_FLAGS --allow-run-as-root --oversubscribe)
foreach(ranks 2 3)
  add_test(NAME mpi.transport.${ranks}_ranks
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${CDPM_MPIEXEC_FLAGS} ${MPIEXEC_PREFLAGS}
                   $<TARGET_FILE:mpi_transport_test> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(mpi.transport.${ranks}_ranks PROPERTIES RUN_SERIAL TRUE TIMEOUT 60 LABELS mpi)
endforeach()
