// Event lowering (compiler/analysis/zero_crossings.h) on hand-built models:
// which relations become crossings, the sign rule of their functions, time
// events, shared crossings, noEvent, the switches of abs/sign/min/max, and the
// hidden outputs of `when` clauses. Expected values are worked out by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "compiler/analysis/analyse.h"
#include "compiler/analysis/zero_crossings.h"
#include "compiler/ir/expression_walk.h"
#include "tests/unit/analysis/model_builder.h"

namespace cdpm::analysis {
namespace {

using ir::ExprId;
using ir::Op;
using testing::Evaluate;
using testing::LeafValues;
using testing::LineOf;
using testing::ModelBuilder;

// The right-hand side of the definition of defined[index].
ExprId DefinitionOf(const ir::ResolvedModel& model, std::uint32_t index) {
  for (const ir::Equation& equation : model.equations) {
    if (equation.form == ir::EquationForm::Definition && equation.target == index) return equation.rhs;
  }
  ADD_FAILURE() << "no definition of defined[" << index << "]";
  return ir::kNoExpr;
}

bool Reaches(const ir::ExprGraph& graph, ExprId root, Op op) {
  ir::ExprVisitedSet visited;
  std::vector<ExprId> nodes;
  ir::ReachableNodes(graph, root, visited, nodes);
  for (ExprId id : nodes) {
    if (graph.node(id).op == op) return true;
  }
  return false;
}

// The leaf values at the model's memories set to `memories`, after `values`'s own inputs.
LeafValues WithMemories(const ir::ResolvedModel& model, LeafValues values, const std::vector<double>& memories) {
  EXPECT_EQ(memories.size(), model.crossings.size());
  values.inputs.resize(model.inputs.size(), std::nan(""));
  for (std::size_t k = 0; k < memories.size(); ++k) values.inputs.at(model.crossings[k].memory_input) = memories[k];
  return values;
}

double Function(const ir::ResolvedModel& model, std::size_t crossing, const LeafValues& values) {
  return Evaluate(model.graph, DefinitionOf(model, model.crossings.at(crossing).function_output), values);
}

struct Lowered {
  SourceManager sources;
  ir::ResolvedModel model;
};

std::unique_ptr<Lowered> Lower(const ModelBuilder& builder) {
  auto lowered = std::make_unique<Lowered>();
  lowered->model = builder.Build(lowered->sources);
  LowerEvents(lowered->model);
  return lowered;
}

TEST(ZeroCrossings, AModelWithoutRelationsIsLeftExactlyAsItIs) {
  ModelBuilder b("Plain");
  std::uint32_t x = b.State("x");
  b.Ddt(x, b(Op::Mul, b.c(-2), b(Op::Sin, b.x(x))));
  SourceManager sources;
  ir::ResolvedModel model = b.Build(sources);
  EXPECT_FALSE(MayHaveEvents(model));
  const std::size_t nodes = model.graph.size();
  const ExprId rhs = model.equations[0].rhs;
  LowerEvents(model);
  EXPECT_EQ(model.graph.size(), nodes);
  EXPECT_EQ(model.equations.size(), 1u);
  EXPECT_EQ(model.equations[0].rhs, rhs);
  EXPECT_TRUE(model.inputs.empty());
  EXPECT_TRUE(model.crossings.empty());
}

TEST(ZeroCrossings, RelationsBetweenParametersAndInputsStayLive) {
  ModelBuilder b("Live");
  std::uint32_t x = b.State("x"), p = b.Parameter("p"), u = b.Input("mode");
  ExprId choice = b(Op::Select, b(Op::And, b(Op::Greater, b.p(p), b.c(0)), b(Op::LessEqual, b.u(u), b.c(1))),
                    b.x(x), b(Op::Abs, b.p(p)));
  b.Ddt(x, b(Op::Select, b(Op::Equal, b.x(x), b.c(1)), choice, b.c(0)));  // == stays live
  SourceManager sources;
  const ir::ResolvedModel before = b.Build(sources);
  ir::ResolvedModel model = before;
  EXPECT_TRUE(MayHaveEvents(model));
  LowerEvents(model);
  EXPECT_TRUE(model.crossings.empty());
  EXPECT_EQ(model.inputs.size(), 1u);
  EXPECT_EQ(model.defined.size(), 0u);
  // Nothing switches: the model is the same, node for node.
  EXPECT_EQ(model.graph.size(), before.graph.size());
  EXPECT_EQ(model.equations[0].rhs, before.equations[0].rhs);
}

// The crossing function of each ordering of x against y holds the relation
// for g > 0 (strict) or g >= 0: a < b gives b - a, a >= b gives a - b.
TEST(ZeroCrossings, TheCrossingFunctionIsPositiveWhereTheRelationHolds) {
  struct Case {
    Op op;
    double g;  // at x = 2, y = 5
    bool strict;
    const char* text;
  };
  for (const Case& c : {Case{Op::Less, 3, true, "x < y"}, Case{Op::LessEqual, 3, false, "x <= y"},
                        Case{Op::Greater, -3, true, "x > y"}, Case{Op::GreaterEqual, -3, false, "x >= y"}}) {
    ModelBuilder b("Order");
    std::uint32_t x = b.State("x"), y = b.State("y");
    b.Ddt(x, b(Op::Select, b(c.op, b.x(x), b.x(y)), b.c(1), b.c(-1)));
    b.Ddt(y, b.c(0));
    auto lowered = Lower(b);
    const ir::ResolvedModel& model = lowered->model;
    ASSERT_EQ(model.crossings.size(), 1u) << c.text;
    const ir::CrossingInfo& crossing = model.crossings[0];
    EXPECT_EQ(crossing.text, c.text);
    EXPECT_EQ(crossing.strict, c.strict) << c.text;
    EXPECT_EQ(crossing.time_sign, 0) << c.text;
    EXPECT_EQ(LineOf(lowered->sources, crossing.span), 2u) << "the equation's line";
    LeafValues at = WithMemories(model, LeafValues::Of({2, 5}), {1});
    EXPECT_DOUBLE_EQ(Function(model, 0, at), c.g) << c.text;
    // The equation reads the memory, not the live relation.
    EXPECT_FALSE(Reaches(model.graph, model.equations[0].rhs, c.op)) << c.text;
    EXPECT_EQ(Evaluate(model.graph, model.equations[0].rhs, at), 1);
    EXPECT_EQ(Evaluate(model.graph, model.equations[0].rhs, WithMemories(model, LeafValues::Of({2, 5}), {0})), -1);
    const ir::Variable& memory = model.inputs.at(crossing.memory_input);
    EXPECT_EQ(memory.kind, ir::VarKind::Discrete);
    EXPECT_FALSE(memory.in_results);
    EXPECT_EQ(memory.name.front(), '$') << "no user name can start with $";
    const ir::Variable& output = model.defined.at(crossing.function_output);
    EXPECT_EQ(output.kind, ir::VarKind::Output);
    EXPECT_FALSE(output.in_results);
  }
}

TEST(ZeroCrossings, OneRelationReadInSeveralPlacesIsOneCrossing) {
  ModelBuilder b("Shared");
  std::uint32_t x = b.State("x"), y = b.State("y"), w = b.Var("w");
  ExprId positive = b(Op::Greater, b.x(x), b.c(0));
  b.Ddt(x, b(Op::Select, positive, b.c(-1), b.c(1)));
  b.Ddt(y, b(Op::Select, positive, b.x(y), b.c(0)));
  b.Define(w, b(Op::Select, b(Op::Greater, b.x(x), b.c(0)), b.c(2), b.c(3)));
  SourceManager sources;
  ir::ResolvedModel model = b.Build(sources);
  model.when_clauses.push_back({positive, {}, {}, {}});
  LowerEvents(model);
  ASSERT_EQ(model.crossings.size(), 1u);
  const ExprId memory = model.graph.Leaf(Op::Input, model.crossings[0].memory_input);
  EXPECT_EQ(model.when_clauses[0].condition, memory);
  for (std::size_t e = 0; e < 3; ++e) EXPECT_TRUE(Reaches(model.graph, model.equations[e].rhs, Op::Input));
}

TEST(ZeroCrossings, NoEventKeepsItsRelationsLiveAndDisappears) {
  ModelBuilder b("NoEvent");
  std::uint32_t x = b.State("x");
  ExprId live = b(Op::NoEvent, b(Op::Select, b(Op::Less, b.x(x), b.c(1)), b(Op::Abs, b.x(x)), b.c(1)));
  b.Ddt(x, b(Op::Add, live, b(Op::Select, b(Op::Less, b.x(x), b.c(1)), b.c(10), b.c(20))));
  auto lowered = Lower(b);
  const ir::ResolvedModel& model = lowered->model;
  // The relation outside noEvent is a crossing; the same one inside stays live.
  ASSERT_EQ(model.crossings.size(), 1u);
  EXPECT_EQ(model.crossings[0].text, "x < 1");
  const ExprId rhs = model.equations[0].rhs;
  EXPECT_FALSE(Reaches(model.graph, rhs, Op::NoEvent));
  EXPECT_TRUE(Reaches(model.graph, rhs, Op::Less));
  EXPECT_TRUE(Reaches(model.graph, rhs, Op::Abs));
  // At x = -0.5 with the memory of x < 1 false (held from before): |x| + 20.
  EXPECT_DOUBLE_EQ(Evaluate(model.graph, rhs, WithMemories(model, LeafValues::Of({-0.5}), {0})), 20.5);
}

TEST(ZeroCrossings, SignHoldsItsBranchAndAbsMinMaxStayLiveWithCrossingsAtTheirKinks) {
  ModelBuilder b("Kinks");
  std::uint32_t x = b.State("x"), y = b.State("y");
  std::uint32_t a = b.Var("a"), s = b.Var("s"), lo = b.Var("lo"), hi = b.Var("hi");
  b.Ddt(x, b.c(1));
  b.Ddt(y, b.c(0));
  b.Define(a, b(Op::Abs, b.x(x)));
  b.Define(s, b(Op::Sign, b.x(x)));
  b.Define(lo, b(Op::Min, b.x(x), b.x(y)));
  b.Define(hi, b(Op::Max, b.x(x), b.x(y)));
  auto lowered = Lower(b);
  const ir::ResolvedModel& model = lowered->model;
  ASSERT_EQ(model.crossings.size(), 5u);
  EXPECT_EQ(model.crossings[0].text, "x >= 0 in abs(x)");
  EXPECT_FALSE(model.crossings[0].strict);
  EXPECT_EQ(model.crossings[1].text, "x > 0 in sign(x)");
  EXPECT_EQ(model.crossings[2].text, "x < 0 in sign(x)");
  EXPECT_EQ(model.crossings[3].text, "y < x in min(x, y)");
  EXPECT_EQ(model.crossings[4].text, "y > x in max(x, y)");
  const auto value = [&](std::uint32_t defined, double xv, std::vector<double> memories) {
    return Evaluate(model.graph, DefinitionOf(model, defined), WithMemories(model, LeafValues::Of({xv, 1}), memories));
  };
  // Memories at the live truth at x = -2, y = 1: the builtins' own values.
  const std::vector<double> truth = {0, 0, 1, 0, 1};
  EXPECT_EQ(value(a, -2, truth), 2);
  EXPECT_EQ(value(s, -2, truth), -1);
  EXPECT_EQ(value(lo, -2, truth), -2);
  EXPECT_EQ(value(hi, -2, truth), 1);
  EXPECT_EQ(value(s, 0, {1, 0, 0, 0, 0}), 0);
  // Past the switch, before the event: sign keeps its branch; abs, min and
  // max, continuous, keep their own values whatever their memories hold.
  const std::vector<double> held = {1, 1, 0, 1, 0};  // as at x = 3
  EXPECT_EQ(value(a, -2, held), 2);
  EXPECT_EQ(value(s, -2, held), 1);
  EXPECT_EQ(value(lo, -2, held), -2);
  EXPECT_EQ(value(hi, -2, held), 1);
  // The functions: x for abs and sign's x > 0, -x for x < 0, x - y and y - x.
  LeafValues at = WithMemories(model, LeafValues::Of({-2, 1}), truth);
  EXPECT_EQ(Function(model, 0, at), -2);
  EXPECT_EQ(Function(model, 1, at), -2);
  EXPECT_EQ(Function(model, 2, at), 2);
  EXPECT_EQ(Function(model, 3, at), -3);
  EXPECT_EQ(Function(model, 4, at), 3);
}

TEST(ZeroCrossings, TimeAgainstValuesOnlyEventsChangeIsATimeEvent) {
  ModelBuilder b("Times");
  std::uint32_t x = b.State("x"), t0 = b.Parameter("t0"), u = b.Input("delay");
  const ExprId time = b.graph().Time();
  const ExprId conditions[] = {
      b(Op::GreaterEqual, time, b.c(2)),                  // +1, not strict, T = 2
      b(Op::Greater, b.c(3), time),                       // -1, strict, T = 3
      b(Op::Less, b(Op::Add, b.p(t0), b.u(u)), time),     // +1, strict, T = t0 + delay
      b(Op::Greater, b(Op::Sin, time), b.c(0)),           // a state event: g = sin(time)
      b(Op::LessEqual, time, b(Op::Mul, b.c(2), b.x(x))),  // a state event: g = 2 x - time
  };
  ExprId sum = b.c(0);
  for (ExprId condition : conditions) sum = b(Op::Add, sum, b(Op::Select, condition, b.c(1), b.c(0)));
  b.Ddt(x, sum);
  auto lowered = Lower(b);
  const ir::ResolvedModel& model = lowered->model;
  ASSERT_EQ(model.crossings.size(), 5u);
  LeafValues at = WithMemories(model, LeafValues::Of({4}), {0, 0, 0, 0, 0});
  at.parameters = {1.5};
  at.inputs.at(u) = 0.25;
  at.time = 0.5;
  struct Expected {
    double time_sign;
    bool strict;
    double function;
  };
  const Expected expected[] = {{1, false, 2}, {-1, true, 3}, {1, true, 1.75}, {0, true, std::sin(0.5)}, {0, false, 7.5}};
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(model.crossings[k].time_sign, expected[k].time_sign) << model.crossings[k].text;
    EXPECT_EQ(model.crossings[k].strict, expected[k].strict) << model.crossings[k].text;
    EXPECT_DOUBLE_EQ(Function(model, k, at), expected[k].function) << model.crossings[k].text;
  }
  EXPECT_EQ(model.crossings[1].text, "3 > time");
  EXPECT_EQ(model.crossings[2].text, "t0 + delay < time");
}

TEST(ZeroCrossings, DefinedValuesSwitchWhenTheyReadAnUnknown) {
  ModelBuilder b("Defined");
  std::uint32_t x = b.State("x"), p = b.Parameter("p");
  std::uint32_t moving = b.Var("moving"), fixed = b.Var("fixed"), outer = b.Var("outer");
  b.Define(fixed, b(Op::Mul, b.p(p), b.c(2)));
  b.Define(outer, b(Op::Add, b.v(moving), b.c(1)));  // declared before what it reads
  b.Define(moving, b(Op::Mul, b.x(x), b.v(fixed)));
  b.Ddt(x, b(Op::Add, b(Op::Select, b(Op::Greater, b.v(outer), b.c(0)), b.c(1), b.c(0)),
             b(Op::Select, b(Op::Greater, b.v(fixed), b.c(0)), b.c(1), b.c(0))));
  auto lowered = Lower(b);
  ASSERT_EQ(lowered->model.crossings.size(), 1u);
  EXPECT_EQ(lowered->model.crossings[0].text, "outer > 0");
}

// The bouncing ball of the issue: when h < 0 { reinit(v, -e * v); bounces = bounces + 1; terminate("...") }.
TEST(ZeroCrossings, AWhenClauseGetsItsConditionAndActionValuesAsHiddenOutputs) {
  ModelBuilder b("Ball");
  std::uint32_t h = b.State("h"), v = b.State("v"), g = b.Parameter("g"), e = b.Parameter("e");
  std::uint32_t bounces = b.Input("bounces");
  b.Ddt(h, b.x(v));
  b.Ddt(v, b(Op::Neg, b.p(g)));
  SourceManager sources;
  ir::ResolvedModel model = b.Build(sources);
  model.inputs[bounces].kind = ir::VarKind::Discrete;
  ir::ExprGraph& graph = model.graph;
  ir::WhenClause clause;
  clause.condition = graph.Make(Op::Less, graph.Leaf(Op::State, h), graph.Constant(0));
  // A relation in an action value stays live: v < 0 ? -e * v : 0.
  ExprId bounce = graph.Make(Op::Mul, graph.Make(Op::Neg, graph.Leaf(Op::Parameter, e)), graph.Leaf(Op::State, v));
  ir::WhenAction reinit;
  reinit.kind = ir::WhenAction::Kind::Reinit;
  reinit.target = v;
  reinit.value = graph.Make(Op::Select, graph.Make(Op::Less, graph.Leaf(Op::State, v), graph.Constant(0)), bounce,
                            graph.Constant(0));
  ir::WhenAction count;
  count.kind = ir::WhenAction::Kind::Assign;
  count.target = bounces;
  count.value = graph.Make(Op::Add, graph.Leaf(Op::Input, bounces), graph.Constant(1));
  ir::WhenAction stop;
  stop.kind = ir::WhenAction::Kind::Terminate;
  stop.reason = "the ball is at rest";
  clause.actions = {reinit, count, stop};
  model.when_clauses.push_back(clause);
  LowerEvents(model);

  ASSERT_EQ(model.crossings.size(), 1u);
  EXPECT_EQ(model.crossings[0].text, "h < 0");
  EXPECT_TRUE(model.crossings[0].strict);
  const ir::WhenClause& lowered = model.when_clauses[0];
  ASSERT_NE(lowered.condition_output, UINT32_MAX);
  EXPECT_EQ(lowered.actions[2].value_output, UINT32_MAX) << "terminate has no value";
  LeafValues at = WithMemories(model, LeafValues::Of({-0.01, -4.2}), {1});
  at.parameters = {9.81, 0.8};
  at.inputs.at(bounces) = 3;
  EXPECT_DOUBLE_EQ(Function(model, 0, at), 0.01) << "g = 0 - h";
  EXPECT_EQ(Evaluate(model.graph, DefinitionOf(model, lowered.condition_output), at), 1);
  EXPECT_DOUBLE_EQ(Evaluate(model.graph, DefinitionOf(model, lowered.actions[0].value_output), at), 0.8 * 4.2);
  EXPECT_EQ(Evaluate(model.graph, DefinitionOf(model, lowered.actions[1].value_output), at), 4);
  EXPECT_TRUE(Reaches(model.graph, lowered.actions[0].value, Op::Less)) << "live in an action value";
  at.inputs.at(model.crossings[0].memory_input) = 0;
  EXPECT_EQ(Evaluate(model.graph, DefinitionOf(model, lowered.condition_output), at), 0);
  for (std::uint32_t k : {lowered.condition_output, lowered.actions[0].value_output, lowered.actions[1].value_output}) {
    EXPECT_FALSE(model.defined[k].in_results);
    EXPECT_EQ(model.defined[k].name.front(), '$');
  }
}

TEST(ZeroCrossings, AnalyseLowersAModelWithALoopAndADae) {
  {
    // x.ddt = -w; w = 0.5 * abs(w) + x: a loop through a kink.
    ModelBuilder b("Loop");
    std::uint32_t x = b.State("x"), w = b.Var("w");
    b.Ddt(x, b(Op::Neg, b.v(w)));
    b.Define(w, b(Op::Add, b(Op::Mul, b.c(0.5), b(Op::Abs, b.v(w))), b.x(x)));
    SourceManager sources;
    DiagnosticEngine diagnostics(sources);
    std::optional<AnalysedModel> analysed = Analyse(b.Build(sources), ir::SolverType::Auto, diagnostics);
    ASSERT_TRUE(analysed);
    EXPECT_EQ(analysed->model.crossings.size(), 1u);
    EXPECT_EQ(analysed->loops.size(), 1u);
    CheckResult checked = Check(b.Build(sources), diagnostics);
    EXPECT_EQ(checked.crossings.size(), 1u);
    EXPECT_EQ(checked.model_class, ModelClass::OdeWithLoop);
  }
  {
    // x.ddt = z; 0 = z - max(x, 1): an index-1 DAE with a switch.
    ModelBuilder b("Dae");
    std::uint32_t x = b.State("x"), z = b.Algebraic("z");
    b.Ddt(x, b.z(z));
    b.AlgebraicResidual(z, b(Op::Sub, b.z(z), b(Op::Max, b.x(x), b.c(1))));
    for (ir::SolverType type : {ir::SolverType::Auto, ir::SolverType::Ode}) {
      SourceManager sources;
      DiagnosticEngine diagnostics(sources);
      std::optional<AnalysedModel> analysed = Analyse(b.Build(sources), type, diagnostics);
      ASSERT_TRUE(analysed);
      EXPECT_EQ(analysed->model.crossings.size(), 1u);
      EXPECT_EQ(analysed->model_class, ModelClass::Dae);
      EXPECT_FALSE(diagnostics.has_errors());
    }
  }
}

}  // namespace
}  // namespace cdpm::analysis
