add_library(cdpm_integrators
  registry.cpp
  solver_failure.cpp
  linear_algebra_memory.cpp
  crossing_watch.cpp
  fixed_step_algorithm.cpp
  euler.cpp
  heun.cpp
  runge_kutta4.cpp
  odeint_support.cpp
  finite_difference_jacobian.cpp
  bulirsch_stoer.cpp
  cash_karp.cpp
  dormand_prince.cpp
  fehlberg78.cpp
  rosenbrock4.cpp
  sundials_support.cpp
  cvode_algorithm.cpp
  cvode_adams.cpp
  cvode_bdf.cpp
  ida.cpp)
target_link_libraries(cdpm_integrators PUBLIC cdpm_options cdpm_catalogue cdpm_runtime_model PRIVATE Boost::headers cdpm_sundials)
# uBLAS range checks make Rosenbrock4 many times slower and only guard uBLAS's own indexing.
target_compile_definitions(cdpm_integrators PRIVATE BOOST_UBLAS_NDEBUG)
# Boost 1.74's uBLAS calls std::allocator::construct, which C++20 removed;
# rosenbrock4 needs uBLAS, so its one file is compiled as C++17.
set_source_files_properties(rosenbrock4.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
cdpm_stage_headers(cdpm_integrators runtime/integrators)
