#include <gtest/gtest.h>

#include "tests/unit/parse/parse_test_support.h"

namespace cdpm::parse::testing {
namespace {

TEST(Declarations, ModelWithEveryDeclarationForm) {
  auto parsed = ParseText(R"(import "std/blocks.cdpm";
model Heat "a heated rod" {
  const N = 5;
  parameter k = 1 "conductivity", c = 2;
  state T[N](start = 300, unit = "K") = 290 "temperature";
  input q;
  output total;
  var mid;
  algebraic z(ddt = -1);
  equations {
    T[0].ddt = k*(T[1] - T[0]);
    for i in 1..N-1 {
      T[i].ddt = k*(T[i-1] - 2*T[i] + T[i+1]);
    }
    z.residual = z - 1;
    total = sum(i in 0..N, T[i]);
  }
})");
  ASSERT_TRUE(parsed->Messages().empty()) << parsed->Messages().front();
  const ast::Module& module = parsed->module;
  ASSERT_EQ(module.imports.size(), 1u);
  EXPECT_EQ(module.imports[0].path, "std/blocks.cdpm");
  ASSERT_EQ(module.models.size(), 1u);
  const ast::Model& model = module.models[0];
  EXPECT_EQ(model.name.text, "Heat");
  EXPECT_EQ(model.description, "a heated rod");
  ASSERT_EQ(model.declarations.size(), 8u);

  const ast::Declaration& c = model.declarations[2];
  EXPECT_EQ(c.kind, ast::DeclKind::Parameter);
  EXPECT_EQ(c.name.text, "c");
  EXPECT_EQ(parsed->Text(c.span), "c = 2");
  EXPECT_EQ(model.declarations[1].description, "conductivity");

  const ast::Declaration& temperature = model.declarations[3];
  EXPECT_EQ(temperature.kind, ast::DeclKind::State);
  EXPECT_EQ(parsed->Show(temperature.size), "N");
  ASSERT_EQ(temperature.attributes.size(), 2u);
  EXPECT_EQ(temperature.attributes[0].name.text, "start");
  EXPECT_EQ(parsed->Show(temperature.attributes[0].value), "300");
  EXPECT_TRUE(temperature.attributes[1].is_string);
  EXPECT_EQ(temperature.attributes[1].string_value, "K");
  EXPECT_EQ(parsed->Text(temperature.attributes[1].span), "unit = \"K\"");
  EXPECT_EQ(parsed->Show(temperature.value), "290");
  EXPECT_EQ(temperature.description, "temperature");
  EXPECT_EQ(model.declarations[7].kind, ast::DeclKind::Algebraic);
  EXPECT_EQ(parsed->Show(model.declarations[7].attributes[0].value), "(-1)");

  ASSERT_EQ(model.equation_blocks.size(), 1u);
  ASSERT_EQ(model.equations.size(), 4u);
  const ast::Equation& first = module.equation(model.equations[0]);
  EXPECT_EQ(first.target.name.text, "T");
  EXPECT_EQ(parsed->Show(first.target.index), "0");
  EXPECT_EQ(first.target.suffix, ast::TargetSuffix::Ddt);
  EXPECT_EQ(parsed->Text(first.span), "T[0].ddt = k*(T[1] - T[0]);");

  const ast::Equation& loop = module.equation(model.equations[1]);
  EXPECT_EQ(loop.kind, ast::EquationKind::For);
  EXPECT_EQ(loop.iterator.text, "i");
  EXPECT_EQ(parsed->Show(loop.lower), "1");
  EXPECT_EQ(parsed->Show(loop.upper), "(N - 1)");
  ASSERT_EQ(loop.body.size(), 1u);
  EXPECT_EQ(parsed->Show(module.equation(loop.body[0]).rhs), "(k * ((T[(i - 1)] - (2 * T[i])) + T[(i + 1)]))");
  EXPECT_EQ(module.equation(model.equations[2]).target.suffix, ast::TargetSuffix::Residual);
  EXPECT_EQ(module.equation(model.equations[3]).target.suffix, ast::TargetSuffix::None);
}

TEST(Declarations, SecondEquationsBlockIsKeptForLaterChecks) {
  auto parsed = ParseText("model M { state x; equations { x.ddt = 1; } equations { } }");
  ASSERT_TRUE(parsed->Messages().empty());
  EXPECT_EQ(parsed->module.models[0].equation_blocks.size(), 2u);
}

TEST(Applications, SettingsIntegratorsComponentsAndConnects) {
  auto parsed = ParseText(R"(application Lab {
  TimeStep = 0.001;
  AdaptiveTimeStep = false;
  integrator DormandPrince { RelativeTolerance = 1e-6; AbsoluteTolerance = 1e-8; }
  integrator IDA { MaxOrder = 5; }
  component pend : Pendulum { SolverType = DAE; T[3] = 5; }
  component ctrl : Pid { }
  connect pend.theta -> ctrl.measured;
  connect ctrl.command[1] -> pend.tau[i];
})");
  ASSERT_TRUE(parsed->Messages().empty()) << parsed->Messages().front();
  ASSERT_EQ(parsed->module.applications.size(), 1u);
  const ast::Application& app = parsed->module.applications[0];
  EXPECT_EQ(app.name.text, "Lab");
  ASSERT_EQ(app.settings.size(), 2u);
  EXPECT_EQ(parsed->Show(app.settings[1].value), "false");
  ASSERT_EQ(app.integrators.size(), 2u);
  EXPECT_EQ(app.integrators[0].algorithm.text, "DormandPrince");
  ASSERT_EQ(app.integrators[0].properties.size(), 2u);
  EXPECT_EQ(app.integrators[1].properties[0].name.text, "MaxOrder");
  ASSERT_EQ(app.components.size(), 2u);
  EXPECT_EQ(app.components[0].model.text, "Pendulum");
  ASSERT_EQ(app.components[0].settings.size(), 2u);
  EXPECT_EQ(parsed->Show(app.components[0].settings[0].value), "DAE");
  EXPECT_EQ(parsed->Show(app.components[0].settings[1].index), "3");
  EXPECT_EQ(parsed->Text(app.components[0].span), "component pend : Pendulum { SolverType = DAE; T[3] = 5; }");
  ASSERT_EQ(app.connects.size(), 2u);
  EXPECT_EQ(app.connects[0].from.component.text, "pend");
  EXPECT_EQ(app.connects[0].to.member.text, "measured");
  EXPECT_EQ(parsed->Show(app.connects[1].from.index), "1");
  EXPECT_EQ(parsed->Text(app.connects[1].to.span), "pend.tau[i]");
  EXPECT_EQ(parsed->Text(app.connects[1].span), "connect ctrl.command[1] -> pend.tau[i];");
}

TEST(Systems, SettingsMembersAndConnects) {
  auto parsed = ParseText(R"(system Lab {
  fs = 100;
  application plant : Plant;
  application ctrl : Control { rank = 1; }
  connect plant.motor.speed -> ctrl.pid.measured;
  connect ctrl.pid.command -> plant.motor.voltage[2];
})");
  ASSERT_TRUE(parsed->Messages().empty()) << parsed->Messages().front();
  ASSERT_EQ(parsed->module.systems.size(), 1u);
  const ast::System& system = parsed->module.systems[0];
  EXPECT_EQ(system.name.text, "Lab");
  ASSERT_EQ(system.settings.size(), 1u);
  EXPECT_EQ(parsed->Show(system.settings[0].value), "100");
  ASSERT_EQ(system.members.size(), 2u);
  EXPECT_EQ(system.members[0].application.text, "Plant");
  EXPECT_EQ(parsed->Text(system.members[0].span), "application plant : Plant;");
  EXPECT_EQ(parsed->Text(system.members[1].span), "application ctrl : Control { rank = 1; }");
  ASSERT_EQ(system.members[1].settings.size(), 1u);
  EXPECT_EQ(system.members[1].settings[0].name.text, "rank");
  ASSERT_EQ(system.connects.size(), 2u);
  ASSERT_EQ(system.connects[0].from.path.size(), 3u);
  EXPECT_EQ(system.connects[0].from.path[2].text, "speed");
  EXPECT_EQ(parsed->Show(system.connects[1].to.index), "2");
  EXPECT_EQ(parsed->Text(system.connects[1].to.span), "plant.motor.voltage[2]");
  EXPECT_EQ(parsed->Text(system.connects[1].span), "connect ctrl.pid.command -> plant.motor.voltage[2];");
}

// `system` is a keyword only at the top level: inside a model it is a name.
TEST(Systems, SystemIsANameInsideModels) {
  auto parsed = ParseText("model M { parameter system = 1; state x; equations { x.ddt = -system * x; } }");
  ASSERT_TRUE(parsed->Messages().empty()) << parsed->Messages().front();
  EXPECT_TRUE(parsed->module.systems.empty());
  ASSERT_EQ(parsed->module.models[0].declarations.size(), 2u);
  EXPECT_EQ(parsed->module.models[0].declarations[0].name.text, "system");
}

TEST(Functions, ParametersAndBody) {
  auto parsed = ParseText("function sat(x, lo, hi) = min(max(x, lo), hi);");
  ASSERT_TRUE(parsed->Messages().empty());
  const ast::Function& function = parsed->module.functions[0];
  EXPECT_EQ(function.name.text, "sat");
  ASSERT_EQ(function.parameters.size(), 3u);
  EXPECT_EQ(function.parameters[2].text, "hi");
  EXPECT_EQ(parsed->Text(function.span), "function sat(x, lo, hi) = min(max(x, lo), hi);");
}

TEST(Lexical, CommentsStringsAndEmptyFile) {
  EXPECT_TRUE(ParseText("")->Messages().empty());
  EXPECT_TRUE(ParseText("// only a comment\n/* and a block\n comment */")->Messages().empty());
  auto parsed = ParseText(R"(model M "say \"hi\" \\ bye" { })");
  ASSERT_TRUE(parsed->Messages().empty());
  EXPECT_EQ(parsed->module.models[0].description, R"(say "hi" \ bye)");
}

}  // namespace
}  // namespace cdpm::parse::testing
