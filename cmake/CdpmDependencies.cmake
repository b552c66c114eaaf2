# Every dependency is a Debian 12 package; a missing one stops configuration
# with the name of the package that provides it.
function(cdpm_require_package found debian_package)
  if(NOT ${found})
    message(FATAL_ERROR "cdpm: missing dependency; install the Debian package '${debian_package}' "
                        "(scripts/bootstrap.sh installs every dependency)")
  endif()
endfunction()

find_package(LLVM 14 CONFIG QUIET)
cdpm_require_package(LLVM_FOUND llvm-14-dev)
find_package(SUNDIALS 6 CONFIG QUIET)
cdpm_require_package(SUNDIALS_FOUND libsundials-dev)
find_package(Boost 1.74 QUIET)
cdpm_require_package(Boost_FOUND libboost-dev)
find_package(Eigen3 3.4 CONFIG QUIET)
cdpm_require_package(Eigen3_FOUND libeigen3-dev)
find_package(pegtl 3.2 CONFIG QUIET)
cdpm_require_package(pegtl_FOUND tao-pegtl-dev)
find_package(CLI11 2 CONFIG QUIET)
cdpm_require_package(CLI11_FOUND libcli11-dev)
find_package(fmt 9 CONFIG QUIET)
cdpm_require_package(fmt_FOUND libfmt-dev)
find_package(nlohmann_json 3 CONFIG QUIET)
cdpm_require_package(nlohmann_json_FOUND nlohmann-json3-dev)
find_package(Threads REQUIRED)
include(CdpmMpi)

if(CDPM_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  cdpm_require_package(GTest_FOUND "libgtest-dev libgmock-dev")
endif()
if(CDPM_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)
  cdpm_require_package(benchmark_FOUND libbenchmark-dev)
endif()

# LLVM's own flags (llvm-config --cxxflags) force -fno-exceptions and C++14,
# so take only its include directories and definitions.
add_library(cdpm_llvm INTERFACE)
separate_arguments(CDPM_LLVM_DEFINITIONS NATIVE_COMMAND "${LLVM_DEFINITIONS}")
target_include_directories(cdpm_llvm SYSTEM INTERFACE ${LLVM_INCLUDE_DIRS})
target_compile_definitions(cdpm_llvm INTERFACE ${CDPM_LLVM_DEFINITIONS})
llvm_map_components_to_libnames(CDPM_LLVM_LIBS core orcjit native passes support target analysis
                                transformutils scalaropts instcombine ipo mc)
target_link_libraries(cdpm_llvm INTERFACE ${CDPM_LLVM_LIBS})

add_library(cdpm_sundials INTERFACE)
target_link_libraries(cdpm_sundials INTERFACE
  SUNDIALS::cvode_shared SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunmatrixsparse_shared
  SUNDIALS::sunlinsoldense_shared SUNDIALS::sunlinsolklu_shared)
