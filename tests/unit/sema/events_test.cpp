// The ir sema produces for events: discretes among the inputs, when clauses
// with their actions, pre(y) lowered to y and noEvent kept as a node.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/unit/sema/sema_test_support.h"

namespace cdpm::sema::testing {
namespace {

using ::testing::IsEmpty;

constexpr const char* kBall = R"(
model Ball {
  parameter g = 9.81, e = 0.8;
  state h = 1, v = 0;
  discrete bounces = 0;
  equations {
    h.ddt = v;
    v.ddt = -g;
    when h < 0 {
      reinit(v, -e*pre(v));
      bounces = pre(bounces) + 1;
    }
  }
}
)";

TEST(Events, BouncingBallHasADiscreteInputAndOneWhenClause) {
  LoadResult result = LoadSource(kBall);
  ASSERT_THAT(result.errors, IsEmpty());
  ASSERT_THAT(result.warnings, IsEmpty());
  const ir::ResolvedModel& model = result.model("Ball");
  ASSERT_EQ(model.inputs.size(), 1u);
  EXPECT_EQ(model.inputs[0].name, "bounces");
  EXPECT_EQ(model.inputs[0].kind, ir::VarKind::Discrete);
  ASSERT_NE(model.inputs[0].start, ir::kNoExpr);
  EXPECT_EQ(Evaluate(model, model.inputs[0].start, {}), 0.0);
  EXPECT_EQ(model.equations.size(), 2u);  // the discrete has no equation
  EXPECT_THAT(model.crossings, IsEmpty());  // event lowering fills them, not sema

  ASSERT_EQ(model.when_clauses.size(), 1u);
  const ir::WhenClause& when = model.when_clauses[0];
  // The raw relation h < 0: a state against a constant.
  const ir::Node& condition = model.graph.node(when.condition);
  EXPECT_EQ(condition.op, ir::Op::Less);
  EXPECT_EQ(model.graph.node(condition.operands[0]).op, ir::Op::State);
  EXPECT_EQ(model.graph.node(condition.operands[0]).index, 0u);
  EXPECT_TRUE(model.graph.IsConstant(condition.operands[1]));
  LeafValues below{.parameters = {9.81, 0.8}, .inputs = {3}, .states = {-0.01, -2}};
  LeafValues above{.parameters = {9.81, 0.8}, .inputs = {3}, .states = {0.01, -2}};
  EXPECT_EQ(Evaluate(model, when.condition, below), 1.0);
  EXPECT_EQ(Evaluate(model, when.condition, above), 0.0);

  ASSERT_EQ(when.actions.size(), 2u);
  const ir::WhenAction& reinit = when.actions[0];
  EXPECT_EQ(reinit.kind, ir::WhenAction::Kind::Reinit);
  EXPECT_EQ(reinit.target, 1u);  // v
  // -e * pre(v) with e = 0.8 and v = -2 before the event.
  EXPECT_DOUBLE_EQ(Evaluate(model, reinit.value, below), 1.6);
  const ir::WhenAction& assign = when.actions[1];
  EXPECT_EQ(assign.kind, ir::WhenAction::Kind::Assign);
  EXPECT_EQ(assign.target, 0u);  // bounces, in inputs
  EXPECT_DOUBLE_EQ(Evaluate(model, assign.value, below), 4.0);
  // pre(bounces) is the discrete's own leaf.
  const ir::Node& sum = model.graph.node(assign.value);
  EXPECT_EQ(sum.op, ir::Op::Add);
  EXPECT_EQ(model.graph.node(sum.operands[0]).op, ir::Op::Input);
  EXPECT_EQ(model.graph.node(sum.operands[0]).index, 0u);
  EXPECT_EQ(reinit.value_output, UINT32_MAX);
  EXPECT_EQ(when.condition_output, UINT32_MAX);
}

TEST(Events, DiscreteArraysAndInputsShareTheInputsInDeclarationOrder) {
  LoadResult result = LoadSource(R"(
model M {
  input w = 5;
  discrete d[3](start = 2, unit = "1") "levels";
  state x = 0;
  equations {
    x.ddt = w + d[2];
    when x > 1 { for i in 0..3 { d[i] = pre(d[i]) + i; } terminate("full"); }
  }
}
)");
  ASSERT_THAT(result.errors, IsEmpty());
  const ir::ResolvedModel& model = result.model("M");
  ASSERT_EQ(model.inputs.size(), 4u);
  EXPECT_EQ(model.inputs[0].kind, ir::VarKind::Input);
  for (int i = 0; i < 3; ++i) {
    const ir::Variable& element = model.inputs[1 + i];
    EXPECT_EQ(element.name, "d[" + std::to_string(i) + "]");
    EXPECT_EQ(element.kind, ir::VarKind::Discrete);
    EXPECT_EQ(element.array_name, "d");
    EXPECT_EQ(element.element, i);
    EXPECT_EQ(element.unit, "1");
    EXPECT_EQ(element.description, "levels");
    EXPECT_EQ(Evaluate(model, element.start, {}), 2.0);
  }
  ASSERT_EQ(model.when_clauses.size(), 1u);
  const std::vector<ir::WhenAction>& actions = model.when_clauses[0].actions;
  ASSERT_EQ(actions.size(), 4u);
  LeafValues values{.inputs = {5, 10, 20, 30}};
  for (std::uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(actions[i].kind, ir::WhenAction::Kind::Assign);
    EXPECT_EQ(actions[i].target, 1 + i);
    EXPECT_EQ(Evaluate(model, actions[i].value, values), 10.0 * (i + 1) + i);
  }
  EXPECT_EQ(actions[3].kind, ir::WhenAction::Kind::Terminate);
  EXPECT_EQ(actions[3].reason, "full");
}

TEST(Events, ForAroundWhenGivesOneClausePerIteration) {
  LoadResult result = LoadSource(R"(
model M {
  state x[2] = 1;
  discrete hits[2] = 0;
  equations {
    for i in 0..2 { x[i].ddt = -x[i]; when x[i] < 0.5 { hits[i] = pre(hits[i]) + 1; } }
  }
}
)");
  ASSERT_THAT(result.errors, IsEmpty());
  const ir::ResolvedModel& model = result.model("M");
  ASSERT_EQ(model.when_clauses.size(), 2u);
  for (std::uint32_t i = 0; i < 2; ++i) {
    const ir::Node& condition = model.graph.node(model.when_clauses[i].condition);
    EXPECT_EQ(model.graph.node(condition.operands[0]).index, i);
    EXPECT_EQ(model.when_clauses[i].actions[0].target, i);
  }
}

TEST(Events, NoEventIsAnIdentityNodeOverNumbersAndTruthValues) {
  LoadResult result = LoadSource(R"(
model M {
  state x = 1;
  output y, z;
  equations {
    x.ddt = -x;
    y = noEvent(abs(x));
    z = noEvent(x > 0) ? 1 : -1;
  }
}
)");
  ASSERT_THAT(result.errors, IsEmpty());
  const ir::ResolvedModel& model = result.model("M");
  const ir::Node& y = model.graph.node(model.equations[1].rhs);
  EXPECT_EQ(y.op, ir::Op::NoEvent);
  EXPECT_EQ(model.graph.node(y.operands[0]).op, ir::Op::Abs);
  EXPECT_EQ(Evaluate(model, model.equations[1].rhs, {.states = {-3}}), 3.0);
  const ir::Node& z = model.graph.node(model.equations[2].rhs);
  EXPECT_EQ(z.op, ir::Op::Select);
  EXPECT_EQ(model.graph.node(z.operands[0]).op, ir::Op::NoEvent);
  EXPECT_EQ(Evaluate(model, model.equations[2].rhs, {.states = {2}}), 1.0);
  EXPECT_EQ(Evaluate(model, model.equations[2].rhs, {.states = {-2}}), -1.0);
}

TEST(Events, PreInAContinuousEquationIsTheVariableItself) {
  LoadResult result = LoadSource("model M { state x = 1; output y; equations { x.ddt = -x; y = pre(x); } }");
  ASSERT_THAT(result.errors, IsEmpty());
  const ir::ResolvedModel& model = result.model("M");
  EXPECT_EQ(model.graph.node(model.equations[1].rhs).op, ir::Op::State);
}

TEST(Events, ADiscreteIsASignalSourceAndItsStartIsOverridden) {
  LoadResult result = LoadSource(R"(
model Relay {
  state x = 0;
  input w = 0;
  discrete u = 1;
  equations {
    x.ddt = -x + u + w;
    when x > 0.5 { u = -1; }
    when x < -0.5 { u = 1; }
  }
}
application App {
  component a : Relay { u = -1; }
  component b : Relay { }
  connect a.u -> b.w;
}
)");
  ASSERT_THAT(result.errors, IsEmpty());
  const ir::Application& application = result.application("App");
  ASSERT_EQ(application.components[0].overrides.size(), 1u);
  EXPECT_EQ(application.components[0].overrides[0].target, "u");
  EXPECT_EQ(application.components[0].overrides[0].value, -1.0);
  ASSERT_EQ(application.connections.size(), 1u);
  EXPECT_EQ(application.connections[0].from.kind, ir::VarKind::Discrete);
  EXPECT_EQ(application.connections[0].from.index, 1u);  // inputs: w, then u
  EXPECT_EQ(application.connections[0].to.kind, ir::VarKind::Input);
  EXPECT_EQ(application.connections[0].to.index, 0u);
}

TEST(Events, ExclusiveConditionsMayChangeOneVariable) {
  LoadResult result = LoadSource(R"(
model M {
  parameter a = 1, b = a + 1;
  state x = 0;
  discrete mode = 0;
  equations {
    x.ddt = 1;
    when x <= a { mode = 1; }
    when x > a && mode == 0 { mode = 2; }
    when noEvent(x >= b + 1) { mode = 3; }
  }
}
)");
  // x <= a and x > a are disjoint; x > a and x >= b + 1 (3, at the defaults)
  // overlap, under noEvent too: only the third block is refused.
  ASSERT_EQ(result.errors.size(), 1u);
  EXPECT_EQ(result.errors[0].substr(0, 5), "10:32");
}

TEST(Events, ThresholdsTouchingAtAClosedEndOverlap) {
  LoadResult result = LoadSource(R"(
model M {
  state x = 0;
  discrete mode = 0;
  equations {
    x.ddt = 1;
    when x <= 1 { mode = 1; }
    when x >= 1 { mode = 2; }
    when x < 0 { mode = 3; }
  }
}
)");
  // x <= 1 and x >= 1 share x = 1; x < 0 overlaps x <= 1 only, reported once for mode.
  ASSERT_EQ(result.errors.size(), 1u);
  EXPECT_EQ(result.errors[0].substr(0, 4), "8:19");
}

TEST(Events, TerminateReasonsUpTo4096BytesAreKept) {
  auto load = [](std::size_t bytes) {
    return LoadSource("model M { state x = 1; equations { x.ddt = -x; when x < 0.5 { terminate(\"" +
                      std::string(bytes, 'r') + "\"); } } }");
  };
  LoadResult longest = load(4096);
  ASSERT_THAT(longest.errors, IsEmpty());
  EXPECT_EQ(longest.model("M").when_clauses[0].actions[0].reason.size(), 4096u);
  LoadResult too_long = load(4097);
  ASSERT_EQ(too_long.errors.size(), 1u);
  EXPECT_NE(too_long.errors[0].find("4097 bytes long, more than the 4096 allowed"), std::string::npos);
}

}  // namespace
}  // namespace cdpm::sema::testing
