# Expressions as calculus: one simplifier, forward and reverse differentiation
# over one rule per operation, substitution, time derivatives and the matrix
# of a loop. Depends on the expression graph only.
add_library(cdpm_symbolic
  simplify.cpp
  derivative_rules.cpp
  differentiate.cpp
  substitute.cpp
  time_derivative.cpp
  loop_matrix.cpp)
target_link_libraries(cdpm_symbolic PUBLIC cdpm_options cdpm_ir)
cdpm_stage_headers(cdpm_symbolic compiler/symbolic)
