// Applications (§7): settings, integrators and their properties (§8),
// components with overrides, and connects.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/unit/sema/sema_test_support.h"

namespace cdpm::sema::testing {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr const char* kModels = R"(
model Plant {
  parameter l = 0.3;
  input tau = 0;
  output angle;
  state theta = 0.1, T[3];
  algebraic z;
  var v;
  equations {
    theta.ddt = tau - l*theta;
    for i in 0..3 { T[i].ddt = -T[i]; }
    z.residual = z - theta;
    angle = theta;
    v = 2*theta;
  }
}
model Pid {
  parameter kp = 1;
  input measured, setpoint;
  output command;
  equations { command = kp*(setpoint - measured); }
}
)";

// The application comes first so that its line numbers are those of the test text.
LoadResult LoadApplication(const std::string& application) { return LoadSource(application + kModels); }

TEST(Applications, SettingsIntegratorsComponentsAndConnectsResolve) {
  LoadResult result = LoadApplication(R"(
application Lab {
  TimeStep = 0.001;
  fs = 100;
  AdaptiveTimeStep = true;
  StopTime = 2*5;
  integrator dormandprince { RelativeTolerance = 1e-6; AbsoluteTolerance = 1e-8; }
  integrator IDA { MaxOrder = 5; }
  component pend : Plant { SolverType = DAE; l = 0.35; theta = 0.2; T = 1; T[1] = 5; tau = 0.5; }
  component ctrl : Pid { kp = 12; }
  connect pend.theta -> ctrl.measured;
  connect pend.T[2] -> ctrl.setpoint;
  connect ctrl.command -> pend.tau;
}
)");
  ASSERT_THAT(result.errors, IsEmpty());
  const ir::Application& lab = result.application("Lab");
  EXPECT_EQ(lab.time_step, 0.001);
  EXPECT_EQ(lab.fs, 100);
  EXPECT_TRUE(lab.adaptive_time_step);
  EXPECT_EQ(lab.stop_time, 10);
  ASSERT_TRUE(lab.ode_integrator && lab.dae_integrator);
  EXPECT_EQ(lab.ode_integrator->algorithm, "DormandPrince");
  ASSERT_EQ(lab.ode_integrator->properties.size(), 2u);
  EXPECT_EQ(lab.ode_integrator->properties[1].name, "AbsoluteTolerance");
  EXPECT_EQ(lab.ode_integrator->properties[1].value, 1e-8);
  EXPECT_EQ(lab.dae_integrator->properties[0].value, 5);

  ASSERT_EQ(lab.components.size(), 2u);
  const ir::Component& pend = lab.components[0];
  EXPECT_EQ(pend.solver_type, ir::SolverType::Dae);
  std::vector<std::string> targets;
  for (const ir::Override& override : pend.overrides) targets.push_back(override.target + "=" + std::to_string(int(override.value * 100)));
  EXPECT_THAT(targets, ElementsAre("l=35", "theta=20", "T[0]=100", "T[1]=100", "T[2]=100", "T[1]=500", "tau=50"));

  ASSERT_EQ(lab.connections.size(), 3u);
  EXPECT_EQ(lab.connections[0].from.kind, ir::VarKind::State);
  EXPECT_EQ(lab.connections[0].from.index, 0u);
  EXPECT_EQ(lab.connections[0].to.component, 1u);
  EXPECT_EQ(lab.connections[0].to.index, 0u);  // measured
  EXPECT_EQ(lab.connections[1].from.index, 3u);  // T[2] after theta, T[0], T[1]
  EXPECT_EQ(lab.connections[1].to.index, 1u);  // setpoint
  EXPECT_EQ(lab.connections[2].from.kind, ir::VarKind::Output);
}

TEST(Applications, DefaultsWhenNothingIsSet) {
  LoadResult result = LoadApplication("application Empty { }\n");
  ASSERT_THAT(result.errors, IsEmpty());
  const ir::Application& empty = result.application("Empty");
  EXPECT_EQ(empty.time_step, 0.001);
  EXPECT_EQ(empty.fs, 100);
  EXPECT_EQ(empty.stop_time, 10);
  EXPECT_FALSE(empty.ode_integrator);
}

TEST(Applications, PropertyAnAlgorithmLacksNamesItsProperties) {
  LoadResult result = LoadApplication("application A { integrator DormandPrince { MaxOrder = 5; RelativeTolerence = 1e-3; } }\n");
  EXPECT_THAT(result.errors,
              ElementsAre(HasSubstr("DormandPrince has no property 'MaxOrder'; its properties are RelativeTolerance, "
                                    "AbsoluteTolerance, MaxTimeStep"),
                          HasSubstr("DormandPrince has no property 'RelativeTolerence'")));
  EXPECT_THAT(result.notes, ElementsAre(HasSubstr("did you mean 'RelativeTolerance'?")));
}

TEST(Applications, OneIntegratorOfEachKind) {
  LoadResult result = LoadApplication(
      "application A {\n  integrator Euler { }\n  integrator CvodeBDF { }\n  integrator RK { }\n  integrator Eulr { }\n}\n");
  EXPECT_THAT(result.errors,
              ElementsAre("3:14: second ODE integrator 'CvodeBDF'; an application has at most one of each kind",
                          HasSubstr("4:14: unknown integration algorithm 'RK'"),
                          "5:14: unknown integration algorithm 'Eulr'; did you mean 'Euler'?"));
  EXPECT_THAT(result.notes, ElementsAre("2:14: first ODE integrator 'Euler' is here"));
}

TEST(Applications, SettingValuesAreValidated) {
  LoadResult result = LoadApplication(R"(application A {
  TimeStep = -1;
  fs = 0;
  AdaptiveTimeStep = yes;
  StopTme = 3;
  StopTime = 1;
  StopTime = 2;
}
)");
  EXPECT_THAT(result.errors, ElementsAre("2:14: 'TimeStep' must be a positive number, but it is -1",
                                         "3:8: 'fs' must be a positive number, but it is 0",
                                         "4:22: 'AdaptiveTimeStep' must be true or false, not 'yes'",
                                         "5:3: unknown application setting 'StopTme'; did you mean 'StopTime'?",
                                         "7:3: 'StopTime' is set twice"));
}

TEST(Applications, TimeStepMustFitInOneCycle) {
  LoadResult longer = LoadApplication("application A { TimeStep = 0.1; fs = 100; }\n");
  EXPECT_THAT(longer.errors, ElementsAre(HasSubstr("TimeStep = 0.1 s is longer than one process cycle (1/fs = 0.01 s)")));
  LoadResult uneven = LoadApplication("application A { TimeStep = 0.003; fs = 100; }\n");
  EXPECT_THAT(uneven.errors, ElementsAre(HasSubstr("one process cycle (1/fs = 0.01 s) is not a whole number of TimeSteps (0.003 s)")));
}

TEST(Applications, PropertyValuesAreValidated) {
  LoadResult result = LoadApplication(R"(application A {
  integrator CvodeBDF { RelativeTolerance = 0; MaxOrder = 9; MaxNumSteps = 2.5; StabilityLimitDetection = true;
                        MinTimeStep = 0.1; MaxTimeStep = 0.01; }
}
)");
  EXPECT_THAT(result.errors, ElementsAre(HasSubstr("'RelativeTolerance' must be a positive number, but it is 0"),
                                         "2:59: CvodeBDF supports orders up to 5, but MaxOrder is 9",
                                         HasSubstr("'MaxNumSteps' must be a whole number, but it is 2.5"),
                                         "3:25: MinTimeStep = 0.1 is larger than MaxTimeStep = 0.01"));
}

TEST(Applications, ComponentsNeedKnownModelsAndOverridableMembers) {
  LoadResult result = LoadApplication(R"(application A {
  component p : Plnt { }
  component q : Plant { SolverType = Dea; angle = 1; lenght = 2; T[3] = 0; }
  component q : Pid { }
}
)");
  EXPECT_THAT(result.errors, ElementsAre(
      "2:17: unknown model 'Plnt'; did you mean 'Plant'?",
      "3:38: 'SolverType' must be Auto, ODE or DAE, not 'Dea'",
      HasSubstr("3:43: cannot override output 'angle' of model 'Plant'"),
      "3:54: model 'Plant' has no parameter, state, algebraic or input named 'lenght'",
      "3:68: index 3 is outside 'T', which has 3 elements (0 to 2)",
      "4:13: redefinition of component 'q'"));
}

TEST(Applications, ConnectsCheckEndpointsDirectionAndSources) {
  LoadResult result = LoadApplication(R"(application A {
  component pend : Plant { }
  component ctrl : Pid { }
  connect pend.thetta -> ctrl.measured;
  connect ctrl.measured -> pend.tau;
  connect pend.angle -> pend.theta;
  connect pend.v -> ctrl.setpoint;
  connect cntrl.command -> pend.tau;
  connect ctrl.command -> pend.tau;
  connect pend.z -> pend.tau;
  connect pend.T -> ctrl.measured;
}
)");
  EXPECT_THAT(result.errors, ElementsAre(
      "4:16: model 'Plant' has no member 'thetta'; did you mean 'theta'?",
      "5:11: 'ctrl.measured' is an input and cannot be a signal source; connect from an output, state or algebraic",
      "6:25: 'pend.theta' is a state; a signal can only go to an input",
      HasSubstr("7:11: 'pend.v' is a var and cannot be a signal source"),
      "8:11: unknown component 'cntrl'; did you mean 'ctrl'?",
      "10:21: input 'pend.tau' already has a source; an input takes one signal",
      HasSubstr("11:11: 'T' is an array of 3 elements")));
  EXPECT_THAT(result.notes, ::testing::Contains("9:3: 'pend.tau' is first connected here"));
}

}  // namespace
}  // namespace cdpm::sema::testing
