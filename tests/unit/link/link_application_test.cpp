// LinkApplication on hand-built applications and compiled models: every name
// resolved to its index, every problem one diagnostic with its id and message.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "compiler/link/link_application.h"

namespace cdpm::link {
namespace {

// A model with parameter k, state x and input u, output y; no code is called.
ir::ResolvedModel Resolved(const std::string& name) {
  ir::ResolvedModel model;
  model.name = name;
  model.parameters.push_back({"k"});
  model.states.push_back({"x", ir::VarKind::State});
  model.inputs.push_back({"u", ir::VarKind::Input});
  model.defined.push_back({"y", ir::VarKind::Output});
  return model;
}

ComponentCode Code(const std::string& name) {
  auto model = std::make_shared<runtime::CompiledModel>();
  model->name = name;
  model->parameter_names = {"k"};
  model->unknown_names = {"x"};
  model->input_names = {"u"};
  model->output_names = {"y"};
  model->parameter_count = 1;
  model->unknown_count = 1;
  model->input_count = 1;
  model->output_count = 1;
  return {model};
}

class LinkTest : public ::testing::Test {
 protected:
  LinkTest() {
    models_ = {Resolved("Plant")};
    target_.application.name = "Loop";
    for (const char* name : {"a", "b"}) {
      ir::Component component;
      component.name = name;
      target_.application.components.push_back(component);
      code_.push_back(Code("Plant"));
    }
  }

  std::optional<RunPlan> Link() { return LinkApplication(target_, models_, code_, request_, diagnostics_); }

  // The one diagnostic the failed link reported.
  const Diagnostic& OnlyDiagnostic() {
    EXPECT_EQ(diagnostics_.diagnostics().size(), 1u);
    return diagnostics_.diagnostics().front();
  }

  SourceManager sources_;
  DiagnosticEngine diagnostics_{sources_};
  std::vector<ir::ResolvedModel> models_;
  RunTarget target_;
  std::vector<ComponentCode> code_;
  RunOverrides request_;
};

TEST_F(LinkTest, ResolvesOverridesParamsAndConnectionsToIndices) {
  target_.application.components[0].overrides.push_back({"x", 2.0, {}});
  target_.application.connections.push_back({{0, ir::VarKind::Output, 0}, {1, ir::VarKind::Input, 0}, {}});
  target_.application.connections.push_back({{1, ir::VarKind::State, 0}, {0, ir::VarKind::Input, 0}, {}});
  request_.params = {"b.k=3"};
  request_.properties = {};
  const std::optional<RunPlan> plan = Link();
  ASSERT_TRUE(plan) << diagnostics_.diagnostics().front().message;
  ASSERT_EQ(plan->components.size(), 2u);
  EXPECT_EQ(plan->components[0].algorithm->name, "RungeKutta4");
  ASSERT_EQ(plan->components[0].overrides.size(), 1u);
  EXPECT_EQ(plan->components[0].overrides[0].slot, runtime::ValueOverride::Slot::Unknown);
  EXPECT_EQ(plan->components[0].overrides[0].value, 2.0);
  ASSERT_EQ(plan->components[1].overrides.size(), 1u);
  EXPECT_EQ(plan->components[1].overrides[0].slot, runtime::ValueOverride::Slot::Parameter);
  EXPECT_EQ(plan->components[1].overrides[0].value, 3.0);
  ASSERT_EQ(plan->routes.size(), 2u);
  EXPECT_EQ(plan->routes[0].source, runtime::ResultColumn::Source::Output);
  EXPECT_EQ(plan->routes[0].to_component, 1u);
  EXPECT_EQ(plan->routes[1].source, runtime::ResultColumn::Source::Unknown);
  EXPECT_TRUE(diagnostics_.diagnostics().empty());
}

TEST_F(LinkTest, UnknownParameterOverride) {
  request_.params = {"a.q=1"};
  EXPECT_FALSE(Link());
  const Diagnostic& diagnostic = OnlyDiagnostic();
  EXPECT_EQ(diagnostic.id, DiagnosticId::NoSuchSettable);
  EXPECT_TRUE(IsUsageError(diagnostic.id));
  EXPECT_EQ(diagnostic.message, "--param: no parameter, start value or input named 'a.q'; did you mean 'a.k'?");
}

TEST_F(LinkTest, ParameterWithoutComponentInsideAnApplication) {
  request_.params = {"k=1"};
  EXPECT_FALSE(Link());
  EXPECT_EQ(OnlyDiagnostic().message,
            "--param: no parameter, start value or input named 'k'; inside an application write COMPONENT.NAME");
}

TEST_F(LinkTest, ComponentOverrideTheModelCannotTake) {
  target_.application.components[1].overrides.push_back({"z", 1.0, {}});
  EXPECT_FALSE(Link());
  EXPECT_EQ(OnlyDiagnostic().id, DiagnosticId::OverrideNotSettable);
  EXPECT_EQ(OnlyDiagnostic().message, "component 'b' sets 'z', which its model cannot take");
}

TEST_F(LinkTest, SignalToAnInputTheCompiledModelLacks) {
  models_[0].inputs.push_back({"w", ir::VarKind::Input});
  target_.application.connections.push_back({{0, ir::VarKind::Output, 0}, {1, ir::VarKind::Input, 1}, {}});
  EXPECT_FALSE(Link());
  EXPECT_EQ(OnlyDiagnostic().id, DiagnosticId::SignalEndNotCompiled);
  EXPECT_FALSE(IsUsageError(OnlyDiagnostic().id));  // a model error: exit 1
  EXPECT_EQ(OnlyDiagnostic().message, "the compiled model 'Plant' has no 'w'");
}

TEST_F(LinkTest, AlgorithmPropertyNotAccepted) {
  request_.properties = {"RelativeTolerance=1e-9"};  // RungeKutta4 has no properties
  EXPECT_FALSE(Link());
  EXPECT_EQ(OnlyDiagnostic().id, DiagnosticId::PropertyRejected);
  EXPECT_EQ(OnlyDiagnostic().message,
            "algorithm 'RungeKutta4' has no property 'RelativeTolerance'; it has no settable properties");
}

TEST_F(LinkTest, PropertyOutOfRange) {
  request_.solver = "CvodeBDF";
  request_.properties = {"MaxNumSteps=0"};
  EXPECT_FALSE(Link());
  EXPECT_EQ(OnlyDiagnostic().message, "'MaxNumSteps' must be a whole number greater than 0, not 0");
}

TEST_F(LinkTest, UnknownProperty) {
  request_.properties = {"RelativeTolerence=1"};
  EXPECT_FALSE(Link());
  EXPECT_EQ(OnlyDiagnostic().id, DiagnosticId::UnknownProperty);
  EXPECT_THAT(OnlyDiagnostic().message,
              ::testing::StartsWith("unknown integrator property 'RelativeTolerence'; did you mean 'RelativeTolerance'?"));
}

TEST_F(LinkTest, MalformedAssignment) {
  request_.params = {"a.k"};
  EXPECT_FALSE(Link());
  EXPECT_EQ(OnlyDiagnostic().id, DiagnosticId::AssignmentSyntax);
  EXPECT_EQ(OnlyDiagnostic().message, "--param expects NAME=VALUE, not 'a.k'");
}

TEST_F(LinkTest, SolverOfAKindNoComponentUses) {
  request_.solver = "IDA";
  EXPECT_FALSE(Link());
  EXPECT_EQ(OnlyDiagnostic().id, DiagnosticId::SolverKindUnused);
  EXPECT_EQ(OnlyDiagnostic().message,
            "'IDA' is a DAE algorithm, but no component of this run is solved as a DAE; add --solver-type DAE");
}

TEST_F(LinkTest, UnknownSolver) {
  request_.solver = "RungeKutta5";
  EXPECT_FALSE(Link());
  EXPECT_EQ(OnlyDiagnostic().id, DiagnosticId::UnknownAlgorithm);
  EXPECT_THAT(OnlyDiagnostic().message,
              ::testing::StartsWith("unknown integration algorithm 'RungeKutta5'; did you mean 'RungeKutta4'?"));
}

TEST(FindSettable, AnArrayNameStandsForEveryElement) {
  runtime::CompiledModel model;
  model.parameter_names = {"T[1]", "T[2]", "k"};
  model.unknown_names = {"T0"};
  const std::vector<Settable> all = FindSettable(model, "T");
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1].index, 1u);
  const std::vector<Settable> one = FindSettable(model, "T0");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].kind, Settable::Kind::Unknown);
}

}  // namespace
}  // namespace cdpm::link
