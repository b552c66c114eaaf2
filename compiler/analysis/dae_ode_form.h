#pragma once

// The ODE form of an index-1 DAE (SolverType ODE, §6). y holds the states;
// each evaluation computes the leading unknowns, every state's derivative,
// every algebraic and every output and var, from y, p, u and t. The equations
// are matched to the leading unknowns (an index-1 DAE matches them all) and
// ordered block-lower-triangularly: an explicit definition of its own
// unknown is computed directly, every other block solves its equations
// F(w) = 0 for its members, exactly when F is affine in them and by Newton
// otherwise (loop_plan.h).

#include <vector>

#include "compiler/analysis/analysed_model.h"

namespace cdpm::analysis {

// The blocks in evaluation order, each block's members in declaration order
// (derivatives by state, then algebraics, then defined values); residual
// blocks come without their solving plan. Grows `model.graph` with the
// residuals of explicit equations (x.ddt - e, y - e). The model must have
// passed CheckDaeStructure.
std::vector<EvaluationBlock> DaeOdeBlocks(ir::ResolvedModel& model);

}  // namespace cdpm::analysis
