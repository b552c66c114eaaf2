#pragma once

// The plan for solving an algebraic loop inside EvaluateDiffEquations
// (SolverType ODE): exact for a linear loop, Newton for a nonlinear one; the
// same for a block of residual equations of a DAE solved as an ODE.

#include "compiler/analysis/analysed_model.h"
#include "compiler/symbolic/differentiate.h"

namespace cdpm::analysis {

// Linear loops up to this size get explicit solutions (Cramer's rule); larger
// ones a dense LU at run time.
inline constexpr std::size_t kMaxEliminatedLoopSize = 3;

// Fills block.solve, matrix, vector, solution and determinant from its
// members, rhs (or residuals) and `linear` flag, growing the graph.
void PlanLoop(symbolic::Engine& engine, EvaluationBlock& block);

}  // namespace cdpm::analysis
