#pragma once

// Structural regularity and structural index of a DAE in residual form: a
// maximum matching of residual equations to unknowns, and when it is not
// perfect, errors naming the over- and under-determined parts.

#include "compiler/analysis/residual_form.h"
#include "compiler/diagnostics/diagnostics.h"

namespace cdpm::analysis {

inline constexpr int kIndexAboveOne = -1;
inline constexpr int kStructurallySingular = -2;

// 0 for an implicit ODE, 1 for an index-1 DAE; kIndexAboveOne or
// kStructurallySingular after reporting the error.
// With `report_index_above_one` false, an index above 1 is returned without an
// error, for index reduction to take over.
int CheckDaeStructure(const ir::ResolvedModel& model, const ResidualSystem& system, DiagnosticEngine& diagnostics,
                      bool report_index_above_one);

}  // namespace cdpm::analysis
