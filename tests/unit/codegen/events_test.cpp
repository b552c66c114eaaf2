// Models with events through the model plan and the JIT: the positions
// DescribeEvents gives the runtime, and the hidden outputs generated code
// computes (crossing functions, conditions, action values, time thresholds)
// against hand computation, with the relations' memories read from u.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "compiler/analysis/analyse.h"
#include "compiler/codegen/model_plan.h"
#include "tests/unit/codegen/jit_support.h"
#include "tests/unit/codegen/model_builder.h"

namespace cdpm::testing {
namespace {

using ir::ExprId;
using ir::Op;

constexpr const char* kSource =
    "model Ball {\n"              // line 1
    "  when h < 0 { ... }\n"      // line 2: the clause, its condition at column 8
    "  speed = abs(v);\n"         // line 3
    "  when time >= t_stop {}\n";  // line 4

SourceSpan SpanOf(FileId file, const std::string& text) {
  const std::string source = kSource;
  const auto begin = static_cast<std::uint32_t>(source.find(text));
  return {file, begin, begin + static_cast<std::uint32_t>(text.size())};
}

// The bouncing ball of the issue, with a discrete count, a continuous
// `speed = abs(v)` and a time event that terminates:
//   h.ddt = v; v.ddt = -g; output speed = abs(v);
//   when h < 0 { reinit(v, -e * v); bounces = bounces + 1; }
//   when time >= t_stop { terminate("long enough"); }
struct Ball {
  SourceManager sources;
  ir::ResolvedModel model;
  std::uint32_t h = 0, v = 1, bounces = 0;

  Ball() {
    ModelBuilder b("Ball");
    ExprId g = b.Parameter("g", b.Number(9.81));
    ExprId e = b.Parameter("e", b.Number(0.8));
    ExprId t_stop = b.Parameter("t_stop", b.Number(2.5));
    ExprId count = b.Input("bounces", 0);
    ExprId height = b.State("h", 1), velocity = b.State("v", 0);
    ExprId speed = b.Output("speed");
    b.SetDdt(height, velocity);
    b.SetDdt(velocity, b.Op(Op::Neg, g));
    b.Define(speed, b.Op(Op::Abs, velocity));
    model = b.model();
    const FileId file = sources.AddFile("ball.cdpm", kSource);
    model.inputs[bounces].kind = ir::VarKind::Discrete;
    model.equations[2].span = SpanOf(file, "speed = abs(v);");
    ir::ExprGraph& graph = model.graph;

    ir::WhenClause bounce;
    bounce.condition = graph.Make(Op::Less, height, graph.Constant(0));
    bounce.span = SpanOf(file, "when h < 0 { ... }");
    bounce.condition_span = SpanOf(file, "h < 0");
    ir::WhenAction reinit;
    reinit.kind = ir::WhenAction::Kind::Reinit;
    reinit.target = v;
    reinit.value = graph.Make(Op::Mul, graph.Make(Op::Neg, e), velocity);
    ir::WhenAction add;
    add.kind = ir::WhenAction::Kind::Assign;
    add.target = bounces;
    add.value = graph.Make(Op::Add, count, graph.Constant(1));
    bounce.actions = {reinit, add};
    model.when_clauses.push_back(bounce);

    ir::WhenClause stop;
    stop.condition = graph.Make(Op::GreaterEqual, graph.Time(), t_stop);
    stop.span = SpanOf(file, "when time >= t_stop {}");
    stop.condition_span = SpanOf(file, "time >= t_stop");
    ir::WhenAction terminate;
    terminate.kind = ir::WhenAction::Kind::Terminate;
    terminate.reason = "long enough";
    stop.actions = {terminate};
    model.when_clauses.push_back(stop);
  }

  analysis::AnalysedModel Analysed(ir::SolverType type = ir::SolverType::Auto) {
    DiagnosticEngine diagnostics(sources);
    std::optional<analysis::AnalysedModel> analysed = analysis::Analyse(model, type, diagnostics);
    EXPECT_TRUE(analysed);
    return std::move(*analysed);
  }
};

std::uint32_t PositionOf(const std::vector<std::string>& names, const std::string& name) {
  auto found = std::find(names.begin(), names.end(), name);
  EXPECT_NE(found, names.end()) << name;
  return static_cast<std::uint32_t>(found - names.begin());
}

TEST(Events, DescribeEventsGivesTheRuntimeThePositionsOfEveryHiddenValue) {
  Ball ball;
  for (ir::SolverType type : {ir::SolverType::Auto, ir::SolverType::Dae}) {
    analysis::AnalysedModel analysed = ball.Analysed(type);
    const codegen::ModelPlan plan = codegen::PlanModel(analysed, false, &ball.sources);
    const runtime::CompiledModel& shell = plan.shell;
    ASSERT_TRUE(shell.has_events());
    // The equations' first: v >= 0 (speed's abs), then h < 0 (the first when), time >= t_stop (the second).
    ASSERT_EQ(shell.crossings.size(), 3u);
    const runtime::ZeroCrossing& hit = shell.crossings[1];
    EXPECT_EQ(hit.text, "h < 0");
    EXPECT_EQ(hit.location, "ball.cdpm:2:8");
    EXPECT_TRUE(hit.strict);
    EXPECT_FALSE(hit.time_event());
    EXPECT_EQ(hit.memory_input, PositionOf(shell.input_names, "$crossing[1]"));
    EXPECT_EQ(hit.function_output, PositionOf(shell.output_names, "$crossing[1].g"));
    EXPECT_EQ(shell.crossings[0].text, "v >= 0 in abs(v)");
    EXPECT_EQ(shell.crossings[0].location, "ball.cdpm:3:3");
    EXPECT_FALSE(shell.crossings[0].strict);
    const runtime::ZeroCrossing& late = shell.crossings[2];
    EXPECT_EQ(late.text, "time >= t_stop");
    EXPECT_EQ(late.time_sign, 1);
    EXPECT_FALSE(late.strict);
    EXPECT_EQ(late.function_output, PositionOf(shell.output_names, "$crossing[2].time"));

    ASSERT_EQ(shell.when_clauses.size(), 2u);
    const runtime::WhenClause& bounce = shell.when_clauses[0];
    EXPECT_EQ(bounce.text, "when h < 0");
    EXPECT_EQ(bounce.location, "ball.cdpm:2:3");
    EXPECT_EQ(bounce.condition_output, PositionOf(shell.output_names, "$when[0].condition"));
    EXPECT_FALSE(bounce.terminates);
    ASSERT_EQ(bounce.actions.size(), 2u);
    EXPECT_EQ(bounce.actions[0].kind, runtime::WhenAction::Kind::Reinit);
    EXPECT_EQ(bounce.actions[0].target, PositionOf(shell.unknown_names, "v"));
    EXPECT_EQ(bounce.actions[0].target_name, "v");
    EXPECT_EQ(bounce.actions[0].value_output, PositionOf(shell.output_names, "$when[0].action[0]"));
    EXPECT_EQ(bounce.actions[1].kind, runtime::WhenAction::Kind::Assign);
    EXPECT_EQ(bounce.actions[1].target, PositionOf(shell.input_names, "bounces"));
    EXPECT_EQ(bounce.actions[1].target_name, "bounces");
    const runtime::WhenClause& stop = shell.when_clauses[1];
    EXPECT_TRUE(stop.terminates);
    EXPECT_EQ(stop.terminate_reason, "long enough");
    EXPECT_TRUE(stop.actions.empty());
    EXPECT_EQ(stop.text, "when time >= t_stop");

    EXPECT_EQ(shell.discrete_inputs, std::vector<std::uint32_t>{PositionOf(shell.input_names, "bounces")});
    // Columns: h, v, speed, then the discrete from u; nothing hidden.
    ASSERT_EQ(shell.columns.size(), 4u);
    EXPECT_EQ(shell.columns[2].name, "speed");
    EXPECT_EQ(shell.columns[3].name, "bounces");
    EXPECT_EQ(shell.columns[3].source, runtime::ResultColumn::Source::Input);
    EXPECT_EQ(shell.columns[3].index, PositionOf(shell.input_names, "bounces"));
  }
}

TEST(Events, GeneratedCodeComputesTheHiddenOutputsFromTheMemories) {
  Ball ball;
  const runtime::CompiledModel compiled = CompileOrFail(ball.Analysed());
  ASSERT_NE(compiled.ode_rhs, nullptr);
  std::vector<double> p(compiled.parameter_storage), y(compiled.unknown_count), yp(compiled.unknown_count);
  std::vector<double> u(compiled.input_count), ydot(compiled.unknown_count), out(compiled.output_count);
  std::vector<double> work(compiled.work_size);
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  EXPECT_EQ(y, (std::vector<double>{1, 0}));
  const runtime::ZeroCrossing& moving_up = compiled.crossings[0];
  const runtime::ZeroCrossing& hit = compiled.crossings[1];
  // Each memory starts at its relation's truth at the start values (h = 1, v = 0, t = 0).
  EXPECT_EQ(u[moving_up.memory_input], 1) << "v >= 0";
  EXPECT_EQ(u[hit.memory_input], 0) << "h < 0";
  EXPECT_EQ(u[compiled.crossings[2].memory_input], 0) << "time >= t_stop";

  const runtime::WhenClause& bounce = compiled.when_clauses[0];
  const std::uint32_t speed = PositionOf(compiled.output_names, "speed");
  const auto evaluate = [&](double t, double h, double v, double hit_memory, double up_memory) {
    y = {h, v};
    u[hit.memory_input] = hit_memory;
    u[moving_up.memory_input] = up_memory;
    ASSERT_EQ(compiled.ode_rhs(t, y.data(), p.data(), u.data(), ydot.data(), out.data(), work.data()),
              runtime::kModelOk);
  };
  u[compiled.discrete_inputs[0]] = 3;  // three bounces so far
  // Just below the floor, falling; h < 0 already held by the event.
  evaluate(0.3, -0.01, -4.2, 1, 0);
  EXPECT_EQ(ydot, (std::vector<double>{-4.2, -9.81}));
  EXPECT_DOUBLE_EQ(out[hit.function_output], 0.01) << "g = -h: h < 0 holds for g > 0";
  EXPECT_EQ(out[bounce.condition_output], 1);
  EXPECT_DOUBLE_EQ(out[bounce.actions[0].value_output], 0.8 * 4.2) << "-e * v";
  EXPECT_EQ(out[bounce.actions[1].value_output], 4) << "bounces + 1";
  EXPECT_EQ(out[speed], 4.2) << "abs(v), continuous, is live";
  EXPECT_EQ(out[moving_up.function_output], -4.2) << "g = v";
  EXPECT_EQ(out[compiled.crossings[2].function_output], 2.5) << "the time event's threshold t_stop";
  EXPECT_EQ(out[compiled.when_clauses[1].condition_output], 0) << "its memory is 0";
  // The same point with the memories the other way: the conditions follow
  // the memories, not the live relations; abs stays live.
  evaluate(0.3, -0.01, -4.2, 0, 1);
  EXPECT_EQ(out[bounce.condition_output], 0);
  EXPECT_EQ(out[speed], 4.2) << "abs(v) whatever the memory of v >= 0";
  EXPECT_DOUBLE_EQ(out[hit.function_output], 0.01);
}

}  // namespace
}  // namespace cdpm::testing
