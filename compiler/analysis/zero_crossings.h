#pragma once

// Event lowering (docs/language.md "Events", docs/abi.md "Models with
// events"): the ir-to-ir pass that makes a model's switches visible to the
// runtime before anything else analyses it.
//
// Every relation (<, <=, >, >=) that can switch while the model runs (it
// depends on a state, an algebraic, a derivative, time, or a defined value
// that does) in an equation or a `when` condition, outside noEvent(...), is
// replaced by a read of its memory: a hidden Discrete input holding its truth
// value (1 or 0), which the runtime changes only at events. Its hidden output
// is its crossing function g (the relation holds for g > 0, or g >= 0 when
// not strict: `a < b` gives g = b - a, strict; `a >= b` gives g = a - b), or,
// for `time op T` with T free of unknowns and time, the threshold T of a time
// event. One relation node of the hash-consed graph is one crossing, wherever
// it is read. sign's two switches are made explicit the same way (`x > 0 ?
// 1 : (x < 0 ? -1 : 0)` with the memories of `x > 0` and `x < 0`). The kinks
// of abs, min and max get crossings too (abs(x): `x >= 0`), so that a step
// ends at them, but their values stay live: they are continuous, and a held
// branch would hand sqrt(max(v, 0)) a negative v inside a step past the kink
// (in a `when` condition a kink needs none: the relation that reads it has one).
// floor and ceil stay live: their jumps are not located (the integrator steps
// across them as before). Relations in action values, relations between
// values only events change (parameters, discretes, inputs), == and != stay
// live. noEvent nodes are removed.
//
// Each `when` condition, once lowered, gets a hidden output (1 while it
// holds, else 0), and each reinit or assignment value a hidden output
// computed with the values before the event.

#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"

namespace cdpm::analysis {

// False for a model that event lowering leaves exactly as it is: no `when`,
// no relation, abs, sign, min, max or noEvent in its graph.
bool MayHaveEvents(const ir::ResolvedModel& model);

// Lowers `model` in place and fills ResolvedModel::crossings,
// WhenClause::condition_output and WhenAction::value_output. Returns at once
// when !MayHaveEvents(model).
void LowerEvents(ir::ResolvedModel& model);

// After index reduction renumbered the states (`states_before` are the
// lowered model's), points each reinit of `reduced` at its state again.
// False after reporting a reinit of a state the reduction demoted.
bool RetargetReinits(const std::vector<ir::Variable>& states_before, ir::ResolvedModel& reduced,
                     DiagnosticEngine& diagnostics);

}  // namespace cdpm::analysis
