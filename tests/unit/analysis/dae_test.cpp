// DAE structure: regular index-1 systems, structurally singular ones with
// their over- and under-determined parts, index above 1 (SolverType ODE on a
// DAE: dae_ode_form_test.cpp).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "compiler/analysis/analyse.h"
#include "tests/unit/analysis/model_builder.h"

namespace cdpm::analysis {
namespace {

using ir::Op;
using testing::LineOf;
using testing::ModelBuilder;

struct Run {
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};
  ir::ResolvedModel model;
  std::optional<AnalysedModel> analysed;
};

std::unique_ptr<Run> AnalyseModel(const ModelBuilder& builder, ir::SolverType solver_type) {
  auto run = std::make_unique<Run>();
  run->model = builder.Build(run->sources);
  run->analysed = Analyse(run->model, solver_type, run->diagnostics);
  return run;
}

TEST(Dae, RegularIndexOneDaeKeepsOneResidualPerUnknown) {
  ModelBuilder b("IndexOne");
  std::uint32_t x = b.State("x");
  std::uint32_t z = b.Algebraic("z");
  b.Ddt(x, b(Op::Add, b(Op::Neg, b.x(x)), b.z(z)));
  b.AlgebraicResidual(z, b(Op::Sub, b.z(z), b(Op::Mul, b.c(2), b.x(x))));
  auto run = AnalyseModel(b, ir::SolverType::Auto);
  ASSERT_TRUE(run->analysed);
  EXPECT_TRUE(run->diagnostics.diagnostics().empty());
  EXPECT_EQ(run->analysed->model_class, ModelClass::Dae);
  EXPECT_EQ(run->analysed->form, EvaluationForm::Dae);
  EXPECT_EQ(run->analysed->structural_index, 1);
  ASSERT_EQ(run->analysed->unknowns.size(), 2u);
  EXPECT_TRUE(run->analysed->unknowns[0].differential());
  EXPECT_FALSE(run->analysed->unknowns[1].differential());
  // x.ddt = -x + z becomes x.ddt - (-x + z): at x = 1, z = 3, x.ddt = 5 that is 5 - 2.
  testing::LeafValues values = testing::LeafValues::Of({1}, {5}, {3});
  EXPECT_DOUBLE_EQ(testing::Evaluate(run->analysed->model.graph, run->analysed->residuals[0], values), 3.0);
  EXPECT_DOUBLE_EQ(testing::Evaluate(run->analysed->model.graph, run->analysed->residuals[1], values), 1.0);
}

TEST(Dae, StructurallySingularDaeNamesOverAndUnderDeterminedParts) {
  ModelBuilder b("Singular");
  std::uint32_t x = b.State("x");
  std::uint32_t z1 = b.Algebraic("z1"), z2 = b.Algebraic("z2");
  b.Ddt(x, b(Op::Neg, b.x(x)));                                               // line 2
  b.AlgebraicResidual(z1, b(Op::Sub, b.z(z1), b.x(x)));                        // line 3
  b.AlgebraicResidual(z2, b(Op::Sub, b.z(z1), b(Op::Mul, b.c(2), b.x(x))));  // line 4, z2 nowhere
  auto run = AnalyseModel(b, ir::SolverType::Auto);
  EXPECT_FALSE(run->analysed);
  ASSERT_EQ(run->diagnostics.diagnostics().size(), 1u);
  const Diagnostic& error = run->diagnostics.diagnostics()[0];
  EXPECT_EQ(error.severity, Severity::Error);
  EXPECT_EQ(error.message,
            "model 'Singular' is structurally singular: 3 equations involve only 2 unknowns, "
            "and 1 unknown appears in no equation");
  ASSERT_EQ(error.notes.size(), 5u);
  EXPECT_EQ(error.notes[0].message, "equation 'x.ddt' is one of 3 equations that involve only 2 unknowns: 'x', 'z1'");
  EXPECT_EQ(LineOf(run->sources, error.notes[0].span), 2u);
  EXPECT_EQ(error.notes[2].message,
            "equation 'z2.residual' is one of 3 equations that involve only 2 unknowns: 'x', 'z1'");
  EXPECT_EQ(LineOf(run->sources, error.notes[2].span), 4u);
  EXPECT_EQ(error.notes[3].message, "'z2' is determined by no equation: it appears in none");
  EXPECT_EQ(LineOf(run->sources, error.notes[3].span), 5u);  // the declarations line
  EXPECT_EQ(run->diagnostics.error_count(), 1u);
}

TEST(Dae, AnUnknownWithoutAnEquationIsUnderDetermined) {
  ModelBuilder b("Missing");
  std::uint32_t x = b.State("x");
  b.Algebraic("lonely");
  b.Ddt(x, b(Op::Neg, b.x(x)));
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  CheckResult result = Check(b.Build(sources), diagnostics);
  EXPECT_FALSE(result.ok());
  ASSERT_EQ(diagnostics.diagnostics().size(), 1u);
  EXPECT_EQ(diagnostics.diagnostics()[0].message,
            "model 'Missing' is structurally singular: 1 unknown appears in no equation");
}

TEST(Dae, CartesianPendulumIsReducedToIndexOne) {
  // The classic index-3 DAE: the length constraint involves positions only.
  ModelBuilder b("CartesianPendulum");
  std::uint32_t px = b.State("px"), py = b.State("py"), vx = b.State("vx"), vy = b.State("vy");
  std::uint32_t lam = b.Algebraic("lam");
  b.Ddt(px, b.x(vx));
  b.Ddt(py, b.x(vy));
  b.Ddt(vx, b(Op::Neg, b(Op::Mul, b.z(lam), b.x(px))));
  b.Ddt(vy, b(Op::Sub, b(Op::Neg, b(Op::Mul, b.z(lam), b.x(py))), b.c(9.81)));
  b.AlgebraicResidual(lam, b(Op::Sub, b(Op::Add, b(Op::Mul, b.x(px), b.x(px)), b(Op::Mul, b.x(py), b.x(py))),
                             b.c(1)));  // line 6
  auto run = AnalyseModel(b, ir::SolverType::Dae);
  ASSERT_TRUE(run->analysed);
  const AnalysedModel& analysed = *run->analysed;
  EXPECT_EQ(analysed.structural_index, 3);
  // Positions and velocities each leave one state to the run: two state sets.
  ASSERT_EQ(analysed.model.state_sets.size(), 2u);
  EXPECT_EQ(analysed.model.state_sets[0].states.size(), 1u);
  EXPECT_EQ(analysed.model.state_sets[1].states.size(), 1u);
  EXPECT_EQ(analysed.model.state_sets[1].candidate_names, (std::vector<std::string>{"px", "py"}));
  // The set states are the only states; the model's own unknowns stay columns of the results.
  ASSERT_EQ(analysed.model.states.size(), 2u);
  EXPECT_FALSE(analysed.model.states[0].in_results);
  std::vector<std::string> shown;
  for (const ir::Variable& algebraic : analysed.model.algebraics) {
    if (algebraic.in_results) shown.push_back(algebraic.name);
  }
  EXPECT_EQ(shown, (std::vector<std::string>{"px", "py", "vx", "vy", "lam"}));
  // 5 model equations, 4 derivatives of them (px.ddt, py.ddt once, the constraint twice), 4 of the sets.
  EXPECT_EQ(analysed.residuals.size(), 13u);
  EXPECT_EQ(analysed.unknowns.size(), 13u);
}

TEST(Dae, DefinedValuesInALoopBecomeAlgebraicUnknowns) {
  ModelBuilder b("PromotedVars");
  std::uint32_t x = b.State("x");
  std::uint32_t z = b.Algebraic("z");
  std::uint32_t v = b.Var("v"), w = b.Var("w"), shown = b.Var("shown");
  b.Ddt(x, b.v(v));
  b.Define(v, b(Op::Add, b(Op::Mul, b.c(0.5), b.v(w)), b.x(x)));
  b.Define(w, b(Op::Add, b.v(v), b.z(z)));
  b.Define(shown, b(Op::Mul, b.v(w), b.c(2)));
  b.AlgebraicResidual(z, b(Op::Sub, b.z(z), b.c(1)));
  auto run = AnalyseModel(b, ir::SolverType::Auto);
  ASSERT_TRUE(run->analysed);
  const AnalysedModel& analysed = *run->analysed;
  ASSERT_EQ(analysed.unknowns.size(), 4u);
  EXPECT_EQ(analysed.unknowns[2].kind, DaeUnknown::Kind::Defined);
  EXPECT_EQ(analysed.unknowns[2].index, v);
  EXPECT_EQ(analysed.unknowns[3].index, w);
  ASSERT_EQ(analysed.explicit_blocks.size(), 1u);
  EXPECT_EQ(analysed.explicit_blocks[0].members[0], (NodeRef{NodeRef::Kind::Defined, shown}));
  EXPECT_EQ(analysed.structural_index, 1);
  ASSERT_EQ(run->diagnostics.diagnostics().size(), 1u);
  EXPECT_EQ(run->diagnostics.diagnostics()[0].message,
            "SolverType Auto: 'v', 'w' of model 'PromotedVars' form a loop and become algebraic unknowns of the DAE");
}

}  // namespace
}  // namespace cdpm::analysis
