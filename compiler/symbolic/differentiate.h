#pragma once

// The symbolic engine: differentiation of expression-graph nodes in forward
// mode (d root / d leaf, or along a tangent per leaf) and in reverse mode
// (every leaf partial of a root in one pass), both through the one rule per
// operation of derivative_rules.h, plus substitution of leaves and time
// derivatives. Every walk is iterative and grows the graph, hash-consing
// sharing what already exists; the simplifier's contract (simplify.h) covers
// every expression built here.
//
// The derivative of any expression with respect to the unknowns, a crossing
// function's included, is Derivative or LeafPartials; nothing else is needed.

#include <functional>
#include <vector>

#include "compiler/ir/expression_walk.h"
#include "compiler/symbolic/simplify.h"

namespace cdpm::symbolic {

struct LeafPartial {
  ir::ExprId leaf = ir::kNoExpr;   // a State, Algebraic, Derivative, Defined, Parameter, Input or Time node
  ir::ExprId value = ir::kNoExpr;  // d expression / d leaf, never the constant 0
};

class Engine : public Simplifier {
 public:
  explicit Engine(ir::ExprGraph& graph) : Simplifier(graph) {}

  // Forward mode: d root / d leaf, where `leaf` is a leaf node's id.
  ir::ExprId Derivative(ir::ExprId root, ir::ExprId leaf);
  // Forward mode along a direction: the sum over the leaves of
  // d root / d leaf * tangent_of(leaf), where tangent_of gives kNoExpr for 0.
  ir::ExprId Tangent(ir::ExprId root, const std::function<ir::ExprId(ir::ExprId leaf)>& tangent_of);
  // Reverse mode: sorted by leaf id. Leaves that only occur inside
  // conditions have no partial.
  std::vector<LeafPartial> LeafPartials(ir::ExprId root);

  // Every node reachable from `root`, ascending (ir::ReachableNodes with the
  // engine's visited set, which many small walks over one graph can share).
  void Reachable(ir::ExprId root, std::vector<ir::ExprId>& out) { ir::ReachableNodes(graph(), root, visited_, out); }

  // `root` with each leaf for which `replacement` returns an id replaced by it.
  ir::ExprId Substitute(ir::ExprId root, const std::function<ir::ExprId(ir::ExprId leaf)>& replacement);

  // d root / dt: time gives 1, states[i] their .ddt (Derivative i), and a
  // Derivative, Algebraic or Defined leaf the leaf `derivative_of` names for
  // its time derivative (index reduction introduces those). Parameters and
  // constants give 0, and so do inputs: the manager holds them over a step.
  ir::ExprId TimeDerivative(ir::ExprId root, const std::function<ir::ExprId(ir::ExprId leaf)>& derivative_of);

 private:
  template <typename TangentOf>
  ir::ExprId Forward(ir::ExprId root, TangentOf tangent_of);

  ir::ExprVisitedSet visited_;
  std::vector<ir::ExprId> order_;
  std::vector<ir::ExprId> memo_;  // by ExprId: the current walk's result per node
};

}  // namespace cdpm::symbolic
