#pragma once

// How nodes and unknowns are named to the user, and how long runs of array
// elements are shortened so that a 1000-member loop stays one line.

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/analysis/analysed_model.h"
#include "compiler/diagnostics/source_manager.h"

namespace cdpm::analysis {

// "dtheta.ddt", "T[3].ddt", "tip_x".
std::string NodeName(const ir::ResolvedModel& model, NodeRef ref);

// The declared variable a node is about.
const ir::Variable& NodeVariable(const ir::ResolvedModel& model, NodeRef ref);

// Names joined by ", ", with each run of three or more consecutive elements of
// one array written as `x[0..999].ddt` (inclusive bounds); each item in single
// quotes when `quoted`; after `max_items` items, ", ...".
std::string CompactList(const ir::ResolvedModel& model, const std::vector<NodeRef>& refs, bool quoted = false,
                        std::size_t max_items = SIZE_MAX);

// A cycle written `a -> b -> a`; a run of four or more consecutive elements
// of one array stepping by one is shortened to `x[0].ddt -> x[1].ddt -> ... -> x[9].ddt`.
std::string CycleText(const ir::ResolvedModel& model, const std::vector<NodeRef>& cycle);

// An equation's source on one line: runs of white space become one space,
// and the closing ';' is dropped ("lam.residual = x^2 + y^2 - L^2").
std::string EquationText(const SourceManager& sources, SourceSpan span);

// An expression of `model`'s graph as the user would write it, with the
// parentheses the language's precedence needs ("h < 0", "x.ddt >= v[2] + 1");
// past `max_length` characters or a deep nesting the rest is "...".
std::string ExprText(const ir::ResolvedModel& model, ir::ExprId id, std::size_t max_length = 120);

}  // namespace cdpm::analysis
