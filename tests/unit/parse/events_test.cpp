// The syntax of events: discrete declarations, when blocks and their statements.

#include <gtest/gtest.h>

#include "tests/unit/parse/parse_test_support.h"

namespace cdpm::parse::testing {
namespace {

using Messages = std::vector<std::string>;

TEST(Events, WhenBlockHoldsItsConditionAndStatements) {
  auto parsed = ParseText(R"(model Ball {
  state h = 1, v = 0;
  discrete bounces = 0, hits[2];
  equations {
    h.ddt = v;
    when h < 0 && v < 0 {
      reinit(v, -0.8*pre(v));
      hits[1] = pre(hits[1]) + 1;
      terminate("a \"quoted\" reason");
    }
  }
})");
  ASSERT_TRUE(parsed->Messages().empty()) << parsed->Messages().front();
  const ast::Module& module = parsed->module;
  const ast::Model& model = module.models[0];
  EXPECT_EQ(model.declarations[2].kind, ast::DeclKind::Discrete);
  EXPECT_EQ(model.declarations[3].kind, ast::DeclKind::Discrete);
  EXPECT_EQ(parsed->Text(module.expr(model.declarations[3].size).span), "2");
  ASSERT_EQ(model.equations.size(), 2u);
  const ast::Equation& when = module.equation(model.equations[1]);
  ASSERT_EQ(when.kind, ast::EquationKind::When);
  EXPECT_EQ(parsed->Show(when.condition), "((h < 0) && (v < 0))");
  EXPECT_EQ(parsed->Text(when.span).substr(0, 4), "when");
  EXPECT_EQ(parsed->Text(when.span).back(), '}');
  ASSERT_EQ(when.body.size(), 3u);

  const ast::Equation& reinit = module.equation(when.body[0]);
  EXPECT_EQ(reinit.kind, ast::EquationKind::Reinit);
  EXPECT_EQ(reinit.target.name.text, "v");
  EXPECT_EQ(reinit.target.index, ast::kNoExpr);
  EXPECT_EQ(parsed->Show(reinit.rhs), "((-0.8) * pre(v))");
  EXPECT_EQ(parsed->Text(reinit.span), "reinit(v, -0.8*pre(v));");

  const ast::Equation& assign = module.equation(when.body[1]);
  EXPECT_EQ(assign.kind, ast::EquationKind::Assign);
  EXPECT_EQ(assign.target.name.text, "hits");
  EXPECT_EQ(parsed->Text(module.expr(assign.target.index).span), "1");

  const ast::Equation& terminate = module.equation(when.body[2]);
  EXPECT_EQ(terminate.kind, ast::EquationKind::Terminate);
  EXPECT_EQ(terminate.reason, "a \"quoted\" reason");
  EXPECT_EQ(parsed->Text(terminate.reason_span), R"("a \"quoted\" reason")");
  EXPECT_EQ(parsed->Text(terminate.span), R"(terminate("a \"quoted\" reason");)");
}

TEST(Events, ReinitTakesAnIndexedState) {
  auto parsed = ParseText("model M { equations { when x[0] > 1 { reinit(x[2], 0); } } }");
  ASSERT_TRUE(parsed->Messages().empty()) << parsed->Messages().front();
  const ast::Module& module = parsed->module;
  const ast::Equation& reinit = module.equation(module.equation(module.models[0].equations[0]).body[0]);
  EXPECT_EQ(reinit.target.name.text, "x");
  EXPECT_EQ(parsed->Text(module.expr(reinit.target.index).span), "2");
  EXPECT_EQ(parsed->Text(reinit.target.span), "x[2]");
}

TEST(Events, ForAndWhenNestBothWays) {
  auto parsed = ParseText(R"(model M { equations {
  for i in 0..3 { when x[i] < 0 { reinit(v[i], 0); } }
  when time > 1 { for i in 0..3 { reinit(v[i], 1); } }
} })");
  ASSERT_TRUE(parsed->Messages().empty()) << parsed->Messages().front();
  const ast::Module& module = parsed->module;
  const ast::Model& model = module.models[0];
  ASSERT_EQ(model.equations.size(), 2u);
  const ast::Equation& loop = module.equation(model.equations[0]);
  ASSERT_EQ(loop.kind, ast::EquationKind::For);
  ASSERT_EQ(loop.body.size(), 1u);
  EXPECT_EQ(module.equation(loop.body[0]).kind, ast::EquationKind::When);
  const ast::Equation& when = module.equation(model.equations[1]);
  ASSERT_EQ(when.kind, ast::EquationKind::When);
  ASSERT_EQ(when.body.size(), 1u);
  const ast::Equation& inner = module.equation(when.body[0]);
  ASSERT_EQ(inner.kind, ast::EquationKind::For);
  EXPECT_EQ(module.equation(inner.body[0]).kind, ast::EquationKind::Reinit);
}

TEST(Events, TerminateIsANameUnlessACallFollows) {
  auto parsed = ParseText("model M { var terminate; equations { terminate = 1; when terminate > 0 { terminate(\"x\"); } } }");
  ASSERT_TRUE(parsed->Messages().empty()) << parsed->Messages().front();
  const ast::Module& module = parsed->module;
  const ast::Model& model = module.models[0];
  EXPECT_EQ(model.declarations[0].name.text, "terminate");
  EXPECT_EQ(module.equation(model.equations[0]).kind, ast::EquationKind::Assign);
  EXPECT_EQ(module.equation(module.equation(model.equations[1]).body[0]).kind, ast::EquationKind::Terminate);
}

TEST(Events, PreAndNoEventAreCalls) {
  auto parsed = ParseText("function f(x) = noEvent(pre(x) > 0 ? 1 : 0);");
  ASSERT_TRUE(parsed->Messages().empty()) << parsed->Messages().front();
  EXPECT_EQ(parsed->Show(parsed->module.functions[0].body), "noEvent(((pre(x) > 0) ? 1 : 0))");
}

TEST(Events, AnErrorInAWhenBlockResumesAtItsNextStatement) {
  auto parsed = ParseText(R"(model M { equations {
  when x < 0 {
    reinit(v 0);
    reinit(x, 1);
  }
  y = 2;
} })");
  EXPECT_EQ(parsed->Messages(),
            (Messages{"3:14: expected ',' and the new value after the state, as in 'reinit(v, 0);'"}));
  const ast::Module& module = parsed->module;
  const ast::Model& model = module.models[0];
  ASSERT_EQ(model.equations.size(), 2u);
  const ast::Equation& when = module.equation(model.equations[0]);
  ASSERT_EQ(when.body.size(), 1u);
  EXPECT_EQ(module.equation(when.body[0]).target.name.text, "x");
  EXPECT_EQ(module.equation(model.equations[1]).target.name.text, "y");
}

TEST(Events, AnUnterminatedWhenBlockNamesItsBrace) {
  auto parsed = ParseText("model M { equations { when x < 0 { reinit(x, 1);");
  EXPECT_EQ(parsed->Messages(), (Messages{"1:49: expected '}' at end of when block"}));
}

TEST(Events, NestedWhenBlocksPastTheNestingLimitAreRefused) {
  std::string text = "model M { equations {";
  for (int i = 0; i < 300; ++i) text += " when x > 0 {";
  for (int i = 0; i < 300; ++i) text += " }";
  text += " } }";
  auto parsed = ParseText(text);
  ASSERT_EQ(parsed->Messages().size(), 1u);
  EXPECT_NE(parsed->Messages()[0].find("nesting is too deep (more than 256 levels)"), std::string::npos)
      << parsed->Messages()[0];
}

}  // namespace
}  // namespace cdpm::parse::testing
