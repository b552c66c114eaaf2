# MPI is optional: without it cdpm runs systems on threads in one process, and
# the MPI transport's functions say that MPI is not built (the driver then
# refuses a start under mpirun with how to get it).
option(CDPM_WITH_MPI "Run systems of applications across processes with MPI (Debian: libopenmpi-dev, openmpi-bin)" ON)
set(CDPM_MPI_HOW_TO_GET "apt-get install libopenmpi-dev openmpi-bin (scripts/bootstrap.sh does), then configure again")
if(CDPM_WITH_MPI)
  find_package(MPI COMPONENTS C QUIET)
  if(MPI_C_FOUND)
    message(STATUS "cdpm: MPI ${MPI_C_VERSION} found (${MPIEXEC_EXECUTABLE}): systems can run under mpirun")
  else()
    message(STATUS "cdpm: MPI not found, building without it; to run systems under mpirun: ${CDPM_MPI_HOW_TO_GET}")
  endif()
else()
  message(STATUS "cdpm: built without MPI (CDPM_WITH_MPI=OFF); to run systems under mpirun: ${CDPM_MPI_HOW_TO_GET} "
                 "with -DCDPM_WITH_MPI=ON")
endif()
if(CDPM_WITH_MPI AND MPI_C_FOUND)
  set(CDPM_HAVE_MPI 1)
else()
  set(CDPM_HAVE_MPI 0)
endif()

# The library cdpm_mpi_transport (runtime/system/mpi_transport.{h,cpp}),
# defined by runtime/system/CMakeLists.txt, so that its headers are staged with
# that layer. It exists with and without MPI; only its .cpp sees mpi.h.
function(cdpm_add_mpi_transport)
  add_library(cdpm_mpi_transport ${PROJECT_SOURCE_DIR}/runtime/system/mpi_transport.cpp)
  target_link_libraries(cdpm_mpi_transport PUBLIC cdpm_options PRIVATE fmt::fmt)
  target_compile_definitions(cdpm_mpi_transport PRIVATE CDPM_HAVE_MPI=${CDPM_HAVE_MPI})
  if(CDPM_HAVE_MPI)
    target_link_libraries(cdpm_mpi_transport PRIVATE MPI::MPI_C)
    # The C API only: mpi.h in C++ would otherwise pull in Open MPI's C++ bindings.
    target_compile_definitions(cdpm_mpi_transport PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  endif()
  cdpm_stage_headers(cdpm_mpi_transport runtime/system)
endfunction()
