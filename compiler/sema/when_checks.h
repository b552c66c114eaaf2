#pragma once

// The checks of `when` blocks that look at more than one statement: reads of
// a discrete the block assigns, and variables two blocks change at one event.

#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/sema/model_scope.h"

namespace cdpm::sema {

// The discretes that the assignments of `when` (and of the `for` loops in it) name.
std::vector<const Symbol*> AssignedDiscretes(const ast::Module& module, const ast::Equation& when,
                                             const ModelScope& scope);

// Reports the first read of one of `assigned` in `value` that is not inside
// pre(...): a when block reads the values before the event, and writing
// pre(d) says so where the block also changes d.
void ReportReadsWithoutPre(const ast::Module& module, ast::ExprId value, const std::vector<const Symbol*>& assigned,
                           DiagnosticEngine& diagnostics);

// Two blocks that reinitialise one state, or assign one discrete, are refused
// unless their conditions are provably exclusive: each holds (as a conjunct)
// a relation between one and the same expression and a constant threshold
// (literals, consts and parameters at their defaults), and the two sets of
// values those relations admit are disjoint.
void CheckSimultaneousActions(const ir::ResolvedModel& model, DiagnosticEngine& diagnostics);

}  // namespace cdpm::sema
