// The CDPSim rotary inverted pendulum (language spec §4, CDPSim's "Algebraic
// Loops" section) in its ODE form, with the dtheta.ddt <-> dphi.ddt loop, and
// in its residual (DAE) form.

#include <gtest/gtest.h>

#include <cmath>

#include "compiler/analysis/analyse.h"
#include "compiler/analysis/explain_loops.h"
#include "tests/unit/analysis/model_builder.h"

namespace cdpm::analysis {
namespace {

using ir::ExprId;
using ir::Op;
using testing::Evaluate;
using testing::LeafValues;
using testing::ModelBuilder;

enum Parameter : std::uint32_t { g, l, r, m_rod, m_arm, c_rod, c_arm };
enum State : std::uint32_t { theta, phi, dtheta, dphi };
const std::vector<double> kParameters = {9.81, 0.3, 0.15, 0.1, 0.2, 0.001, 0.01};
const std::vector<double> kStates = {0.1, 0.2, 0.3, -0.4};
constexpr double kTau = 0.05;

struct Pendulum {
  ModelBuilder b{"RotaryPendulum"};
  ExprId dtheta_rhs, dphi_rhs, tip_x_rhs;

  explicit Pendulum() {
    for (const char* name : {"g", "l", "r", "m_rod", "m_arm", "c_rod", "c_arm"}) b.Parameter(name);
    b.Input("tau");
    for (const char* name : {"theta", "phi", "dtheta", "dphi"}) b.State(name);
    b.Var("tip_x");
    auto mul = [&](ExprId x, ExprId y) { return b(Op::Mul, x, y); };
    // 6/(7*l) * (g*sin(theta) - r*dphi.ddt*cos(theta) - 2*c_rod/m_rod*dtheta)
    dtheta_rhs = mul(b(Op::Div, b.c(6), mul(b.c(7), b.p(l))),
                     b(Op::Sub, b(Op::Sub, mul(b.p(g), b(Op::Sin, b.x(theta))),
                                  mul(mul(b.p(r), b.ddt(dphi)), b(Op::Cos, b.x(theta)))),
                       mul(b(Op::Div, mul(b.c(2), b.p(c_rod)), b.p(m_rod)), b.x(dtheta))));
    // 1/(r^2*(m_rod + m_arm/3)) * (0.5*m_rod*r*l*dtheta^2*sin(theta)
    //   - 0.5*m_rod*r*l*dtheta.ddt*cos(theta) - c_arm*dphi + tau)
    ExprId coupling = mul(mul(mul(b.c(0.5), b.p(m_rod)), b.p(r)), b.p(l));
    dphi_rhs = mul(b(Op::Div, b.c(1),
                     mul(b(Op::Pow, b.p(r), b.c(2)), b(Op::Add, b.p(m_rod), b(Op::Div, b.p(m_arm), b.c(3))))),
                   b(Op::Add,
                     b(Op::Sub,
                       b(Op::Sub, mul(mul(coupling, b(Op::Pow, b.x(dtheta), b.c(2))), b(Op::Sin, b.x(theta))),
                         mul(mul(coupling, b.ddt(dtheta)), b(Op::Cos, b.x(theta)))),
                       mul(b.p(c_arm), b.x(dphi))),
                     b.u(0)));
    tip_x_rhs = b(Op::Add, mul(b.p(r), b(Op::Cos, b.x(phi))),
                  mul(mul(b.p(l), b(Op::Sin, b.x(theta))), b(Op::Sin, b.x(phi))));
  }

  void OdeForm() {
    b.Ddt(theta, b.x(dtheta));
    b.Ddt(phi, b.x(dphi));
    b.Ddt(dtheta, dtheta_rhs);  // line 4
    b.Ddt(dphi, dphi_rhs);      // line 5
    b.Define(0, tip_x_rhs);
  }

  // As CDPSim's EvaluateAlgebraicEquations writes it: x.residual = x.ddt - e.
  void ResidualForm() {
    b.StateResidual(theta, b(Op::Sub, b.ddt(theta), b.x(dtheta)));
    b.StateResidual(phi, b(Op::Sub, b.ddt(phi), b.x(dphi)));
    b.StateResidual(dtheta, b(Op::Sub, b.ddt(dtheta), dtheta_rhs));
    b.StateResidual(dphi, b(Op::Sub, b.ddt(dphi), dphi_rhs));
    b.Define(0, tip_x_rhs);
  }
};

// The two angular accelerations from the equations of motion, as a 2x2 linear
// system solved by hand: a + A r cos(theta) b = f1, B C cos(theta) a + b = f2.
std::pair<double, double> HandSolvedAccelerations() {
  const std::vector<double>& p = kParameters;
  const std::vector<double>& s = kStates;
  double A = 6 / (7 * p[l]), B = 1 / (p[r] * p[r] * (p[m_rod] + p[m_arm] / 3)), C = 0.5 * p[m_rod] * p[r] * p[l];
  double cos_theta = std::cos(s[theta]), sin_theta = std::sin(s[theta]);
  double f1 = A * (p[g] * sin_theta - 2 * p[c_rod] / p[m_rod] * s[dtheta]);
  double f2 = B * (C * s[dtheta] * s[dtheta] * sin_theta - p[c_arm] * s[dphi] + kTau);
  double k12 = A * p[r] * cos_theta, k21 = B * C * cos_theta;
  double det = 1 - k12 * k21;
  return {(f1 - k12 * f2) / det, (f2 - k21 * f1) / det};
}

LeafValues PendulumValues() {
  LeafValues values;
  values.parameters = kParameters;
  values.inputs = {kTau};
  values.states = kStates;
  return values;
}

TEST(Pendulum, OdeFormHasTheLinearLoopTheCdpsimDocumentationDescribes) {
  Pendulum pendulum;
  pendulum.OdeForm();
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  ir::ResolvedModel model = pendulum.b.Build(sources);
  CheckResult result = Check(model, diagnostics);
  EXPECT_EQ(result.model_class, ModelClass::OdeWithLoop);
  EXPECT_EQ(ModelClassName(result.model_class), "ODE with algebraic loop");
  ASSERT_EQ(result.loops.size(), 1u);
  EXPECT_TRUE(result.loops[0].linear);
  EXPECT_EQ(result.loops[0].members,
            (std::vector<NodeRef>{{NodeRef::Kind::Derivative, dtheta}, {NodeRef::Kind::Derivative, dphi}}));
  ASSERT_EQ(diagnostics.diagnostics().size(), 1u);
  const Diagnostic& warning = diagnostics.diagnostics()[0];
  EXPECT_EQ(warning.message,
            "algebraic loop of 2 equations, linear in its members: dtheta.ddt -> dphi.ddt -> dtheta.ddt");
  EXPECT_EQ(testing::LineOf(sources, warning.notes[0].span), 4u);
  EXPECT_EQ(testing::LineOf(sources, warning.notes[1].span), 5u);
  EXPECT_EQ(ExplainLoops(model, result.loops),
            "model RotaryPendulum: algebraic loop 1 of 1: 2 equations, linear in its members\n"
            "  members: dtheta.ddt, dphi.ddt\n"
            "  cycle: dtheta.ddt -> dphi.ddt -> dtheta.ddt\n"
            "  incidence (row: the member's equation; x: reads the column's member):\n"
            "                1 2\n"
            "  1 dtheta.ddt  . x\n"
            "  2 dphi.ddt    x .\n");
}

TEST(Pendulum, SolverTypeOdeSolvesTheLoopExactlyBySymbolicElimination) {
  Pendulum pendulum;
  pendulum.OdeForm();
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::optional<AnalysedModel> analysed = Analyse(pendulum.b.Build(sources), ir::SolverType::Ode, diagnostics);
  ASSERT_TRUE(analysed);
  EXPECT_EQ(analysed->form, EvaluationForm::Ode);
  const EvaluationBlock* loop = nullptr;
  for (const EvaluationBlock& block : analysed->blocks) {
    if (block.is_loop) loop = &block;
  }
  ASSERT_NE(loop, nullptr);
  EXPECT_EQ(loop->solve, LoopSolve::SymbolicElimination);
  ASSERT_EQ(loop->solution.size(), 2u);
  const ir::ExprGraph& graph = analysed->model.graph;
  LeafValues values = PendulumValues();
  auto [expected_a, expected_b] = HandSolvedAccelerations();
  double a = Evaluate(graph, loop->solution[0], values), b = Evaluate(graph, loop->solution[1], values);
  EXPECT_NEAR(a, expected_a, 1e-12 * std::fabs(expected_a));
  EXPECT_NEAR(b, expected_b, 1e-12 * std::fabs(expected_b));
  EXPECT_NE(Evaluate(graph, loop->determinant, values), 0.0);
  // The solution satisfies both original equations.
  values.derivatives = {0, 0, a, b};
  EXPECT_NEAR(Evaluate(graph, pendulum.dtheta_rhs, values), a, 1e-12 * std::fabs(a));
  EXPECT_NEAR(Evaluate(graph, pendulum.dphi_rhs, values), b, 1e-12 * std::fabs(b));
  ASSERT_EQ(diagnostics.diagnostics().size(), 2u);
  EXPECT_EQ(diagnostics.diagnostics()[1].message,
            "SolverType ODE: the algebraic loop dtheta.ddt -> dphi.ddt -> dtheta.ddt of model 'RotaryPendulum' is "
            "solved inside EvaluateDiffEquations by symbolic elimination (it is linear)");
}

TEST(Pendulum, SolverTypeAutoConvertsTheLoopToResidualFormForIda) {
  Pendulum pendulum;
  pendulum.OdeForm();
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::optional<AnalysedModel> analysed = Analyse(pendulum.b.Build(sources), ir::SolverType::Auto, diagnostics);
  ASSERT_TRUE(analysed);
  EXPECT_EQ(analysed->form, EvaluationForm::Dae);
  ASSERT_EQ(analysed->unknowns.size(), 4u);
  for (const DaeUnknown& unknown : analysed->unknowns) EXPECT_TRUE(unknown.differential());
  ASSERT_EQ(analysed->explicit_blocks.size(), 1u);  // tip_x, computed from y
  ASSERT_EQ(diagnostics.diagnostics().size(), 2u);
  EXPECT_EQ(diagnostics.diagnostics()[1].severity, Severity::Note);
  EXPECT_EQ(diagnostics.diagnostics()[1].message,
            "SolverType Auto: model 'RotaryPendulum' converted to residual form and solved by IDA");
  // At the consistent derivatives every residual vanishes.
  auto [a, b] = HandSolvedAccelerations();
  LeafValues values = PendulumValues();
  values.derivatives = {kStates[dtheta], kStates[dphi], a, b};
  for (ExprId residual : analysed->residuals) {
    EXPECT_NEAR(Evaluate(analysed->model.graph, residual, values), 0.0, 1e-12);
  }
  values.derivatives[dphi] += 1;
  EXPECT_NEAR(Evaluate(analysed->model.graph, analysed->residuals[dphi], values), 1.0, 1e-12);
}

TEST(Pendulum, ResidualFormIsADaeOfIndexZeroWithoutLoopWarnings) {
  Pendulum pendulum;
  pendulum.ResidualForm();
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  ir::ResolvedModel model = pendulum.b.Build(sources);
  CheckResult result = Check(model, diagnostics);
  EXPECT_EQ(result.model_class, ModelClass::Dae);
  EXPECT_TRUE(result.loops.empty());
  EXPECT_EQ(result.structural_index, 0);
  EXPECT_TRUE(diagnostics.diagnostics().empty());
  std::optional<AnalysedModel> analysed = Analyse(model, ir::SolverType::Dae, diagnostics);
  ASSERT_TRUE(analysed);
  EXPECT_EQ(analysed->residuals.size(), 4u);
  // SolverType ODE solves the residual form's coupled accelerations as one linear block.
  std::optional<AnalysedModel> as_ode = Analyse(model, ir::SolverType::Ode, diagnostics);
  ASSERT_TRUE(as_ode);
  EXPECT_FALSE(diagnostics.has_errors());
  EXPECT_EQ(as_ode->form, EvaluationForm::Ode);
  const EvaluationBlock& coupled = as_ode->blocks.at(as_ode->blocks.size() - 2);  // before tip_x
  EXPECT_EQ(coupled.members, (std::vector<NodeRef>{{NodeRef::Kind::Derivative, dtheta}, {NodeRef::Kind::Derivative, dphi}}));
  EXPECT_EQ(coupled.solve, LoopSolve::SymbolicElimination);
}

}  // namespace
}  // namespace cdpm::analysis
