// SolverType ODE on an index-1 DAE: the equations matched to the leading
// unknowns (derivatives, algebraics, defined values), the blocks in
// block-lower-triangular order, each solved directly, exactly or by Newton.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "compiler/analysis/analyse.h"
#include "tests/unit/analysis/model_builder.h"

namespace cdpm::analysis {
namespace {

using ir::Op;
using testing::Evaluate;
using testing::LeafValues;
using testing::ModelBuilder;

struct Run {
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};
  ir::ResolvedModel model;
  std::optional<AnalysedModel> analysed;
};

std::unique_ptr<Run> AnalyseAsOde(const ModelBuilder& builder) {
  auto run = std::make_unique<Run>();
  run->model = builder.Build(run->sources);
  run->analysed = Analyse(run->model, ir::SolverType::Ode, run->diagnostics);
  return run;
}

// The block whose members include `member`, or blocks.size().
std::size_t BlockOf(const AnalysedModel& analysed, NodeRef member) {
  for (std::size_t k = 0; k < analysed.blocks.size(); ++k) {
    const std::vector<NodeRef>& members = analysed.blocks[k].members;
    if (std::find(members.begin(), members.end(), member) != members.end()) return k;
  }
  return analysed.blocks.size();
}

NodeRef Ddt(std::uint32_t state) { return {NodeRef::Kind::Derivative, state}; }
NodeRef Algebraic(std::uint32_t algebraic) { return {NodeRef::Kind::Algebraic, algebraic}; }
NodeRef Defined(std::uint32_t defined) { return {NodeRef::Kind::Defined, defined}; }

// The Cartesian pendulum at index 1: the position constraint differentiated twice by hand.
TEST(DaeOdeForm, IndexOnePendulumSolvesAccelerationsAndForceInOneLinearBlock) {
  ModelBuilder b("Pendulum1");
  const std::uint32_t m = b.Parameter("m"), g = b.Parameter("g");
  const std::uint32_t x = b.State("x"), y = b.State("y"), vx = b.State("vx"), vy = b.State("vy");
  const std::uint32_t lam = b.Algebraic("lam");
  b.Ddt(x, b.x(vx));
  b.Ddt(y, b.x(vy));
  b.Ddt(vx, b(Op::Div, b(Op::Neg, b(Op::Mul, b.z(lam), b.x(x))), b.p(m)));
  b.Ddt(vy, b(Op::Sub, b(Op::Div, b(Op::Neg, b(Op::Mul, b.z(lam), b.x(y))), b.p(m)), b.p(g)));
  // lam.residual = vx^2 + vy^2 + x*vx.ddt + y*vy.ddt
  b.AlgebraicResidual(lam, b(Op::Add, b(Op::Add, b(Op::Mul, b.x(vx), b.x(vx)), b(Op::Mul, b.x(vy), b.x(vy))),
                             b(Op::Add, b(Op::Mul, b.x(x), b.ddt(vx)), b(Op::Mul, b.x(y), b.ddt(vy)))));
  auto run = AnalyseAsOde(b);
  ASSERT_TRUE(run->analysed);
  const AnalysedModel& analysed = *run->analysed;
  EXPECT_EQ(analysed.form, EvaluationForm::Ode);
  EXPECT_EQ(analysed.model_class, ModelClass::Dae);
  ASSERT_EQ(analysed.blocks.size(), 3u);
  // x.ddt and y.ddt are the explicit definitions they were written as.
  for (std::uint32_t state : {x, y}) {
    const EvaluationBlock& block = analysed.blocks.at(BlockOf(analysed, Ddt(state)));
    EXPECT_FALSE(block.is_loop);
    EXPECT_EQ(block.rhs, std::vector<ir::ExprId>{run->model.equations[state].rhs});
  }
  const EvaluationBlock& coupled = analysed.blocks.back();
  EXPECT_EQ(coupled.members, (std::vector<NodeRef>{Ddt(vx), Ddt(vy), Algebraic(lam)}));
  EXPECT_TRUE(coupled.is_loop);
  EXPECT_TRUE(coupled.linear);
  ASSERT_EQ(coupled.solve, LoopSolve::SymbolicElimination);
  // By hand: vx^2 + vy^2 - lam (x^2 + y^2)/m - g y = 0.
  const double mv = 1.5, gv = 9.81, xv = 0.6, yv = -0.8, vxv = 0.4, vyv = 0.3;
  const double lam_expected = mv * (vxv * vxv + vyv * vyv - gv * yv) / (xv * xv + yv * yv);
  LeafValues values = LeafValues::Of({xv, yv, vxv, vyv});
  values.parameters = {mv, gv};
  ASSERT_EQ(coupled.solution.size(), 3u);
  EXPECT_NEAR(Evaluate(analysed.model.graph, coupled.solution[2], values), lam_expected, 1e-12);
  EXPECT_NEAR(Evaluate(analysed.model.graph, coupled.solution[0], values), -lam_expected * xv / mv, 1e-12);
  EXPECT_NEAR(Evaluate(analysed.model.graph, coupled.solution[1], values), -lam_expected * yv / mv - gv, 1e-12);

  ASSERT_EQ(run->diagnostics.diagnostics().size(), 1u);
  EXPECT_EQ(run->diagnostics.diagnostics()[0].message,
            "SolverType ODE: DAE model 'Pendulum1' is solved as an ODE: inside each evaluation of "
            "EvaluateDiffEquations, 'vx.ddt', 'vy.ddt', 'lam' are solved exactly (a linear block of 3, by symbolic "
            "elimination)");
}

// Declared a, b but b is needed first: the order follows the dependencies.
TEST(DaeOdeForm, BlocksFollowDependenciesNotDeclarations) {
  ModelBuilder b("Chain");
  const std::uint32_t x = b.State("x");
  const std::uint32_t a = b.Algebraic("a"), c = b.Algebraic("c");
  b.Ddt(x, b(Op::Neg, b.z(a)));
  b.AlgebraicResidual(a, b(Op::Sub, b.z(a), b(Op::Mul, b.c(2), b.z(c))));
  b.AlgebraicResidual(c, b(Op::Sub, b.z(c), b.x(x)));
  auto run = AnalyseAsOde(b);
  ASSERT_TRUE(run->analysed);
  const AnalysedModel& analysed = *run->analysed;
  ASSERT_EQ(analysed.blocks.size(), 3u);
  EXPECT_EQ(analysed.blocks[0].members, std::vector<NodeRef>{Algebraic(c)});
  EXPECT_EQ(analysed.blocks[1].members, std::vector<NodeRef>{Algebraic(a)});
  EXPECT_EQ(analysed.blocks[2].members, std::vector<NodeRef>{Ddt(x)});
  EXPECT_TRUE(analysed.blocks[0].is_loop);
  EXPECT_EQ(analysed.blocks[0].solve, LoopSolve::SymbolicElimination);
  EXPECT_FALSE(analysed.blocks[2].is_loop);
}

// `w = z*z + x` must determine z, because `z.residual = w - 4` involves only w:
// the matching, not the way the equations are written, says what each solves.
TEST(DaeOdeForm, ExplicitEquationSolvesForTheUnknownTheMatchingGivesIt) {
  ModelBuilder b("Backwards");
  const std::uint32_t x = b.State("x");
  const std::uint32_t z = b.Algebraic("z");
  const std::uint32_t w = b.Var("w");
  b.Ddt(x, b(Op::Neg, b.z(z)));
  b.Define(w, b(Op::Add, b(Op::Mul, b.z(z), b.z(z)), b.x(x)));
  b.AlgebraicResidual(z, b(Op::Sub, b.v(w), b.c(4)));
  auto run = AnalyseAsOde(b);
  ASSERT_TRUE(run->analysed);
  const AnalysedModel& analysed = *run->analysed;
  ASSERT_EQ(analysed.blocks.size(), 3u);
  EXPECT_EQ(analysed.blocks[0].members, std::vector<NodeRef>{Defined(w)});
  EXPECT_EQ(analysed.blocks[0].solve, LoopSolve::SymbolicElimination);
  EXPECT_EQ(analysed.blocks[1].members, std::vector<NodeRef>{Algebraic(z)});
  EXPECT_FALSE(analysed.blocks[1].linear);
  EXPECT_EQ(analysed.blocks[1].solve, LoopSolve::Newton);
  // The Newton residual is w - (z*z + x): 4 - (9 + 1) at z = 3, x = 1, w = 4.
  LeafValues values = LeafValues::Of({1}, {}, {3});
  values.defined = {4};
  EXPECT_DOUBLE_EQ(Evaluate(analysed.model.graph, analysed.blocks[1].vector.at(0), values), -6.0);
  ASSERT_EQ(analysed.blocks[1].matrix.size(), 1u);
  EXPECT_DOUBLE_EQ(Evaluate(analysed.model.graph, analysed.blocks[1].matrix[0].value, values), -6.0);  // -2z
  EXPECT_EQ(analysed.blocks[2].members, std::vector<NodeRef>{Ddt(x)});
  ASSERT_EQ(run->diagnostics.diagnostics().size(), 1u);
  EXPECT_EQ(run->diagnostics.diagnostics()[0].message,
            "SolverType ODE: DAE model 'Backwards' is solved as an ODE: inside each evaluation of "
            "EvaluateDiffEquations, 'w' is solved exactly (linear in it); 'z' is solved by Newton iteration from the "
            "previous solution (nonlinear in it)");
}

}  // namespace
}  // namespace cdpm::analysis
