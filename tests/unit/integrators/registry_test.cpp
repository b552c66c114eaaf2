// The registry's metadata against CDPSim's table, name lookup, and the
// property checks that `--set`, integrator blocks and the checker rely on.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "runtime/catalogue/algorithm_table.h"
#include "runtime/integrators/integration_base.h"
#include "runtime/catalogue/property_settings.h"
#include "tests/unit/integrators/integrator_harness.h"
#include "tests/unit/integrators/test_models.h"

namespace cdpm::test {
namespace {

using namespace cdpm::runtime;
using ::testing::HasSubstr;

const AlgorithmInfo& InfoOf(std::string_view name) {
  const AlgorithmInfo* info = AlgorithmCatalogue::Instance().Find(name);
  EXPECT_NE(info, nullptr) << name;
  return *info;
}

TEST(Registry, ListsTheElevenAlgorithmsInTableOrder) {
  std::vector<std::string> names;
  for (const AlgorithmInfo* info : AlgorithmCatalogue::Instance().All()) names.push_back(info->name);
  const std::vector<std::string> expected = {"Euler",      "Heun",        "RungeKutta4", "BulirschStoer",
                                             "CashKarp",   "DormandPrince", "Fehlberg78", "Rosenbrock4",
                                             "CvodeAdams", "CvodeBDF",    "IDA"};
  ASSERT_GE(names.size(), expected.size());
  names.resize(expected.size());
  EXPECT_EQ(names, expected);
}

TEST(Registry, FindsNamesIgnoringCase) {
  EXPECT_EQ(InfoOf("cvodebdf").name, "CvodeBDF");
  EXPECT_EQ(InfoOf("RUNGEKUTTA4").name, "RungeKutta4");
  EXPECT_EQ(AlgorithmCatalogue::Instance().Find("RungeKutta5"), nullptr);
  EXPECT_EQ(AlgorithmRegistry::Instance().Create("NoSuchAlgorithm"), nullptr);
  for (const AlgorithmInfo* info : AlgorithmCatalogue::Instance().All()) {
    std::unique_ptr<IntegrationBase> algorithm = AlgorithmRegistry::Instance().Create(info->name);
    ASSERT_NE(algorithm, nullptr) << info->name;
    EXPECT_EQ(algorithm->Info().name, info->name);
  }
}

// Rows of CDPSim's table: order, concept, internal state, dense output, error estimate, CPU usage.
TEST(Registry, MetadataMatchesTheCdpsimTable) {
  struct Row {
    const char* name;
    const char* order;
    bool implicit, internal_state, dense_output, error_estimation;
    int error_estimate_order;
    const char* cpu_usage;
  };
  const Row rows[] = {
      {"Euler", "1", false, false, false, false, 0, "Very low"},
      {"Heun", "2", false, false, false, false, 0, "Low"},
      {"RungeKutta4", "4", false, false, false, false, 0, "Moderate"},
      {"BulirschStoer", "Variable (1-16)", false, false, true, true, 0, "High"},
      {"CashKarp", "5", false, false, false, true, 4, "Moderate"},
      {"DormandPrince", "5", false, true, true, true, 4, "Moderate"},
      {"Fehlberg78", "8", false, false, false, true, 7, "Very high"},
      {"Rosenbrock4", "4", true, false, true, true, 0, "Very high"},
      {"CvodeAdams", "Variable (1-12)", true, true, true, true, 0, "Moderate"},
      {"CvodeBDF", "Variable (1-5)", true, true, true, true, 0, "Moderate"},
      {"IDA", "Variable (1-5)", true, true, true, true, 0, "Moderate"},
  };
  for (const Row& row : rows) {
    const AlgorithmInfo& info = InfoOf(row.name);
    EXPECT_EQ(info.OrderText(), row.order) << row.name;
    EXPECT_EQ(info.implicit, row.implicit) << row.name;
    EXPECT_EQ(info.internal_state, row.internal_state) << row.name;
    EXPECT_EQ(info.dense_output, row.dense_output) << row.name;
    EXPECT_EQ(info.error_estimation, row.error_estimation) << row.name;
    EXPECT_EQ(info.error_estimate_order, row.error_estimate_order) << row.name;
    EXPECT_EQ(info.cpu_usage, row.cpu_usage) << row.name;
    EXPECT_FALSE(info.usage.empty()) << row.name;
  }
  EXPECT_EQ(InfoOf("IDA").kind, AlgorithmKind::Dae);
  EXPECT_EQ(InfoOf("CvodeBDF").kind, AlgorithmKind::Ode);
}

TEST(Registry, PropertiesEachAlgorithmAccepts) {
  EXPECT_EQ(PropertyList(InfoOf("Euler")), "none");
  EXPECT_EQ(PropertyList(InfoOf("DormandPrince")), "RelativeTolerance, AbsoluteTolerance, MaxTimeStep");
  EXPECT_EQ(PropertyList(InfoOf("CvodeAdams")),
            "RelativeTolerance, AbsoluteTolerance, MinTimeStep, MaxTimeStep, MaxOrder, MaxNumSteps");
  EXPECT_EQ(PropertyList(InfoOf("CvodeBDF")), "RelativeTolerance, AbsoluteTolerance, MinTimeStep, MaxTimeStep, "
                                              "MaxOrder, MaxNumSteps, StabilityLimitDetection");
  EXPECT_EQ(PropertyList(InfoOf("IDA")), PropertyList(InfoOf("CvodeAdams")));
}

TEST(Registry, TableRowsForCdpmSolvers) {
  EXPECT_EQ(AlgorithmTableHeader().size(), 11u);
  const std::vector<std::string> cash_karp = {"CashKarp (Boost.Odeint)",
                                              "ODE",
                                              "5",
                                              "Explicit",
                                              "No",
                                              "No",
                                              "Yes (4)",
                                              "No",
                                              "Moderate",
                                              "RelativeTolerance, AbsoluteTolerance, MaxTimeStep",
                                              "Non-stiff systems; good balance of accuracy and performance."};
  EXPECT_EQ(AlgorithmTableRow(InfoOf("CashKarp")), cash_karp);
  const std::vector<std::string> ida = AlgorithmTableRow(InfoOf("IDA"));
  EXPECT_EQ(ida[0], "IDA (SUNDIALS)");
  EXPECT_EQ(ida[1], "DAE");
  EXPECT_EQ(ida[2], "Variable (1-5)");
  EXPECT_EQ(ida[6], "Yes (Adaptive)");
  EXPECT_EQ(ida[7], "Yes");
  EXPECT_EQ(AlgorithmTableRow(InfoOf("Euler"))[0], "Euler");
}

TEST(Properties, AppliesValidValues) {
  Properties properties;
  EXPECT_EQ(ApplyProperty(InfoOf("CvodeBDF"), "RelativeTolerance", 1e-9, properties), std::nullopt);
  EXPECT_EQ(ApplyProperty(InfoOf("CvodeBDF"), "MaxOrder", 3, properties), std::nullopt);
  EXPECT_EQ(ApplyProperty(InfoOf("CvodeBDF"), "MaxNumSteps", 2000, properties), std::nullopt);
  EXPECT_EQ(ApplyProperty(InfoOf("CvodeBDF"), "StabilityLimitDetection", 1, properties), std::nullopt);
  EXPECT_EQ(ApplyProperty(InfoOf("CvodeBDF"), "MaxTimeStep", 0, properties), std::nullopt);
  EXPECT_DOUBLE_EQ(properties.relative_tolerance, 1e-9);
  EXPECT_EQ(properties.max_order, 3);
  EXPECT_EQ(properties.max_num_steps, 2000);
  EXPECT_TRUE(properties.stability_limit_detection);
}

TEST(Properties, RejectsOutOfRangeValues) {
  Properties properties;
  const AlgorithmInfo& bdf = InfoOf("CvodeBDF");
  EXPECT_THAT(ApplyProperty(bdf, "RelativeTolerance", 0, properties).value_or(""), HasSubstr("greater than 0"));
  EXPECT_THAT(ApplyProperty(bdf, "AbsoluteTolerance", -1e-8, properties).value_or(""), HasSubstr("greater than 0"));
  EXPECT_THAT(ApplyProperty(bdf, "MinTimeStep", -1, properties).value_or(""), HasSubstr("0 or greater"));
  EXPECT_THAT(ApplyProperty(bdf, "MaxOrder", 2.5, properties).value_or(""), HasSubstr("whole number"));
  EXPECT_THAT(ApplyProperty(bdf, "MaxOrder", -1, properties).value_or(""), HasSubstr("whole number"));
  EXPECT_THAT(ApplyProperty(bdf, "MaxNumSteps", 0, properties).value_or(""), HasSubstr("greater than 0"));
  EXPECT_THAT(ApplyProperty(bdf, "StabilityLimitDetection", 2, properties).value_or(""), HasSubstr("0 (false) or 1"));
  EXPECT_THAT(ApplyProperty(bdf, "RelativeTolerance", std::nan(""), properties).value_or(""), HasSubstr("finite"));
  EXPECT_DOUBLE_EQ(properties.relative_tolerance, Properties{}.relative_tolerance);
}

TEST(Properties, MissingPropertyNamesTheOnesTheAlgorithmHas) {
  Properties properties;
  EXPECT_EQ(ApplyProperty(InfoOf("CvodeAdams"), "StabilityLimitDetection", 1, properties),
            "algorithm 'CvodeAdams' has no property 'StabilityLimitDetection'; its properties are RelativeTolerance, "
            "AbsoluteTolerance, MinTimeStep, MaxTimeStep, MaxOrder, MaxNumSteps");
  EXPECT_EQ(ApplyProperty(InfoOf("Euler"), "RelativeTolerance", 1e-6, properties),
            "algorithm 'Euler' has no property 'RelativeTolerance'; it has no settable properties");
  EXPECT_THAT(ApplyProperty(InfoOf("DormandPrince"), "MinTimeStep", 1e-3, properties).value_or(""),
              HasSubstr("its properties are RelativeTolerance, AbsoluteTolerance, MaxTimeStep"));
  EXPECT_THAT(ApplyProperty(InfoOf("IDA"), "relativetolerance", 1e-6, properties).value_or(""),
              HasSubstr("has no property 'relativetolerance'"));
}

// MaxOrder 0 and any value above the method's maximum both mean the maximum,
// so they take exactly the steps of the maximum; order 1 takes many more.
struct OrderCase {
  const char* algorithm;
  int method_maximum;
};

class MaxOrderFallback : public ::testing::TestWithParam<OrderCase> {};

std::size_t StepsWithMaxOrder(std::string_view algorithm, int max_order) {
  RunSettings settings;
  settings.stop_time = 3;
  settings.time_step = 3;
  settings.parameters = {2.0};
  settings.properties.max_order = max_order;
  settings.properties.relative_tolerance = 1e-6;
  settings.properties.max_num_steps = 1000000;
  const bool dae = algorithm == "IDA";
  RunResult result = RunAlgorithm(algorithm, dae ? PendulumResidualModel() : OscillatorModel(), settings);
  EXPECT_TRUE(result.status.ok()) << algorithm << " MaxOrder " << max_order << ": " << result.status.failure().reason;
  return result.internal_steps;
}

TEST_P(MaxOrderFallback, ZeroAndTooLargeMeanTheMaximum) {
  const std::size_t at_maximum = StepsWithMaxOrder(GetParam().algorithm, GetParam().method_maximum);
  EXPECT_EQ(StepsWithMaxOrder(GetParam().algorithm, 0), at_maximum);
  EXPECT_EQ(StepsWithMaxOrder(GetParam().algorithm, GetParam().method_maximum + 1), at_maximum);
  EXPECT_EQ(StepsWithMaxOrder(GetParam().algorithm, 1000), at_maximum);
  EXPECT_GT(StepsWithMaxOrder(GetParam().algorithm, 1), 2 * at_maximum);
}

INSTANTIATE_TEST_SUITE_P(Sundials, MaxOrderFallback,
                         ::testing::Values(OrderCase{"CvodeAdams", 12}, OrderCase{"CvodeBDF", 5}, OrderCase{"IDA", 5}),
                         [](const auto& info) { return std::string(info.param.algorithm); });

TEST(SparseLinearSolver, KluSolvesALargeSparseModelWithItsSparseJacobian) {
  // 200 unknowns, 598 nonzeros (1.5%): the KLU rule applies.
  heat_sparse_jacobian_calls = 0;
  RunSettings settings;
  settings.stop_time = 0.1;
  settings.time_step = 0.01;
  settings.properties.relative_tolerance = 1e-8;
  settings.properties.absolute_tolerance = 1e-12;
  settings.properties.max_num_steps = 10000;
  RunResult result = RunAlgorithm("CvodeBDF", HeatEquationModel(), settings);
  ASSERT_TRUE(result.status.ok()) << result.status.failure().reason;
  EXPECT_GT(heat_sparse_jacobian_calls, 0);
  const double pi = 3.14159265358979323846;
  const double n = static_cast<double>(kHeatPoints);
  const double lambda = 4 * (n + 1) * (n + 1) * std::pow(std::sin(pi / (2 * (n + 1))), 2);
  for (std::size_t i = 0; i < kHeatPoints; i += 20) {
    const double exact = std::sin(pi * static_cast<double>(i + 1) / (n + 1)) * std::exp(-lambda * 0.1);
    EXPECT_NEAR(result.y[i], exact, 1e-6 * std::abs(exact) + 1e-10) << i;
  }
}

}  // namespace
}  // namespace cdpm::test
