// Generated code against the reference evaluator, on random points, for every
// operator and built-in of the expression graph.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "tests/unit/codegen/jit_support.h"
#include "tests/unit/codegen/model_builder.h"
#include "tests/unit/codegen/reference_evaluator.h"

namespace cdpm::testing {
namespace {

using ir::ExprId;
using ir::Op;

struct Case {
  std::string name;
  ExprId expression;
};

// One output per construct, over states x, y, parameters a, b, input u and time.
struct EveryConstruct {
  ModelBuilder builder{"EveryConstruct"};
  ExprId a, b, u, x, y;
  std::vector<Case> cases;

  EveryConstruct() {
    a = builder.Parameter("a", builder.Number(0.75));
    b = builder.Parameter("b", builder.Op(Op::Mul, a, builder.Number(2.0)));
    u = builder.Input("u", 0.1);
    x = builder.State("x", 0.3);
    y = builder.State("y", -0.4);
    ExprId ax = builder.Op(Op::Mul, a, x);
    ExprId yb = builder.Op(Op::Add, y, builder.Op(Op::Mul, b, u));
    for (Op op : {Op::Neg, Op::Sin, Op::Cos, Op::Tan, Op::Asin, Op::Acos, Op::Atan, Op::Sinh, Op::Cosh, Op::Tanh,
                  Op::Exp, Op::Log, Op::Log10, Op::Log2, Op::Sqrt, Op::Cbrt, Op::Abs, Op::Sign, Op::Floor, Op::Ceil, Op::NoEvent})
      Add(std::string(ir::OpName(op)), builder.Op(op, ax));
    for (Op op : {Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Pow, Op::Atan2, Op::Hypot, Op::Min, Op::Max, Op::Fmod})
      Add(std::string(ir::OpName(op)), builder.Op(op, ax, yb));
    for (double exponent : {2.0, 3.0, 0.5, -1.0, -2.5})
      Add("pow constant " + std::to_string(exponent), builder.Op(Op::Pow, x, builder.Number(exponent)));
    for (Op op : {Op::Less, Op::LessEqual, Op::Greater, Op::GreaterEqual, Op::Equal, Op::NotEqual})
      Add(std::string(ir::OpName(op)), Choose(builder.Op(op, x, y)));
    ExprId x_positive = builder.Op(Op::Greater, x, builder.Number(0.0));
    ExprId y_positive = builder.Op(Op::Greater, y, builder.Number(0.0));
    Add("&&", Choose(builder.Op(Op::And, x_positive, y_positive)));
    Add("||", Choose(builder.Op(Op::Or, x_positive, y_positive)));
    Add("!", Choose(builder.Op(Op::Not, x_positive)));
    Add("nested ?:", builder.Op(Op::Select, x_positive, builder.Op(Op::Select, y_positive, x, y), ax));
    Add("time", builder.Op(Op::Mul, builder.g().Time(), x));
    Add("parameters only", builder.Op(Op::Sin, builder.Op(Op::Mul, a, b)));
    Add("long sum", builder.g().Balanced(Op::Add, {x, y, ax, yb, a, b, u}));

    ExprId first = builder.Var("first");
    builder.Define(first, builder.Op(Op::Mul, x, y));
    builder.SetDdt(x, builder.Op(Op::Sub, first, ax));
    builder.SetDdt(y, builder.Op(Op::Add, builder.Ddt(x), builder.Op(Op::Cos, first)));
    for (std::size_t k = 0; k < cases.size(); ++k) {
      ExprId output = builder.Output("out" + std::to_string(k));
      builder.Define(output, cases[k].expression);
    }
  }

  void Add(std::string name, ExprId expression) { cases.push_back({std::move(name), expression}); }
  ExprId Choose(ExprId condition) {
    return builder.Op(Op::Select, condition, builder.Op(Op::Add, x, a), builder.Op(Op::Sub, y, b));
  }
};

void ExpectEveryConstructMatchesTheReference(const jit::CompileOptions& options) {
  EveryConstruct model;
  runtime::CompiledModel compiled = CompileOrFail(model.builder.OdeInOrder(), options);
  ASSERT_NE(compiled.ode_rhs, nullptr);
  ASSERT_EQ(compiled.output_count, model.cases.size());

  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> value(-1.5, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    EvaluationPoint point;
    point.t = value(random);
    point.states = {value(random), value(random)};
    point.parameters = {value(random), value(random)};
    point.inputs = {value(random)};
    if (trial % 10 == 0) point.states[1] = point.states[0];  // hits ==, <=, >= on equality

    std::vector<double> p = point.parameters;
    p.resize(compiled.parameter_storage);
    std::vector<unsigned char> preset(compiled.parameter_count + compiled.unknown_count + compiled.input_count, 0);
    for (std::size_t i = 0; i < compiled.parameter_count; ++i) preset[i] = 1;
    std::vector<double> y = point.states, yp(2), u = point.inputs, work(compiled.work_size);
    preset[2] = preset[3] = preset[4] = 1;
    ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), preset.data(), work.data()),
              runtime::kModelOk);
    std::vector<double> ydot(2), out(compiled.output_count);
    ASSERT_EQ(compiled.ode_rhs(point.t, y.data(), p.data(), u.data(), ydot.data(), out.data(), work.data()),
              runtime::kModelOk);

    ReferenceEvaluator reference(model.builder.model(), point);
    EXPECT_TRUE(WithinOneUlp(ydot[0], reference.Derivative(0))) << ydot[0];
    EXPECT_TRUE(WithinOneUlp(ydot[1], reference.Derivative(1))) << ydot[1];
    for (std::size_t k = 0; k < model.cases.size(); ++k) {
      double expected = reference.Evaluate(model.cases[k].expression);
      EXPECT_TRUE(WithinOneUlp(out[k], expected))
          << model.cases[k].name << ": generated " << out[k] << ", reference " << expected;
    }
  }
}

TEST(GeneratedCode, MatchesTheReferenceEvaluatorForEveryConstruct) { ExpectEveryConstructMatchesTheReference({}); }

// Large models compile at the lighter levels; their results must not change.
TEST(GeneratedCode, MatchesTheReferenceEvaluatorAtEveryOptimizationLevel) {
  for (jit::OptimizationLevel level : {jit::OptimizationLevel::O0, jit::OptimizationLevel::O1}) {
    SCOPED_TRACE(static_cast<int>(level));
    jit::CompileOptions options;
    options.level = level;
    ExpectEveryConstructMatchesTheReference(options);
  }
}

TEST(GeneratedCode, InitializeFillsDefaultsInOrderDerivedSlotsAndStarts) {
  EveryConstruct model;
  runtime::CompiledModel compiled = CompileOrFail(model.builder.OdeInOrder());
  // sin(a*b) is parameter-only, so it is hoisted into a derived slot.
  ASSERT_GT(compiled.parameter_storage, compiled.parameter_count);
  std::vector<double> p(compiled.parameter_storage, -99), y(2, -99), yp(2, -99), u(1, -99), work(compiled.work_size);
  std::vector<unsigned char> preset(5, 0);
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), preset.data(), work.data()),
            runtime::kModelOk);
  EXPECT_EQ(p[0], 0.75);
  EXPECT_EQ(p[1], 1.5);  // b = a * 2 reads the default of a
  EXPECT_EQ(y[0], 0.3);
  EXPECT_EQ(y[1], -0.4);
  EXPECT_EQ(u[0], 0.1);

  // A preset a changes b's default and the derived slots; a preset y stays.
  std::fill(preset.begin(), preset.end(), 0);
  p[0] = 2.0;
  y[1] = 7.0;
  preset[0] = 1;
  preset[3] = 1;
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), preset.data(), work.data()),
            runtime::kModelOk);
  EXPECT_EQ(p[1], 4.0);
  EXPECT_EQ(y[1], 7.0);
  EXPECT_EQ(y[0], 0.3);
  bool found_sin_ab = false;
  for (std::size_t k = compiled.parameter_count; k < compiled.parameter_storage; ++k)
    found_sin_ab = found_sin_ab || p[k] == std::sin(2.0 * 4.0);
  EXPECT_TRUE(found_sin_ab);
}

TEST(GeneratedCode, SmallChunksGiveTheSameResults) {
  EveryConstruct model;
  runtime::CompiledModel whole = CompileOrFail(model.builder.OdeInOrder());
  jit::CompileOptions tiny;
  tiny.chunk_budget = 8;  // dozens of functions across several modules
  runtime::CompiledModel chunked = CompileOrFail(model.builder.OdeInOrder(), tiny);
  std::vector<double> p(whole.parameter_storage), y(2), yp(2), u(1), work(whole.work_size);
  ASSERT_EQ(whole.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  std::vector<double> p2(chunked.parameter_storage), y2(2), yp2(2), u2(1), work2(chunked.work_size);
  ASSERT_EQ(chunked.initialize(p2.data(), y2.data(), yp2.data(), u2.data(), nullptr, work2.data()), runtime::kModelOk);
  std::vector<double> ydot(2), out(whole.output_count), ydot2(2), out2(whole.output_count);
  ASSERT_EQ(whole.ode_rhs(0.5, y.data(), p.data(), u.data(), ydot.data(), out.data(), work.data()), runtime::kModelOk);
  ASSERT_EQ(chunked.ode_rhs(0.5, y2.data(), p2.data(), u2.data(), ydot2.data(), out2.data(), work2.data()),
            runtime::kModelOk);
  for (std::size_t k = 0; k < out.size(); ++k) EXPECT_TRUE(WithinOneUlp(out[k], out2[k])) << model.cases[k].name;
  EXPECT_EQ(ydot, ydot2);
}

TEST(GeneratedCode, DescribesItsInterface) {
  EveryConstruct model;
  runtime::CompiledModel compiled = CompileOrFail(model.builder.OdeInOrder());
  EXPECT_EQ(compiled.name, "EveryConstruct");
  EXPECT_FALSE(compiled.dae);
  EXPECT_EQ(compiled.parameter_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(compiled.unknown_names, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(compiled.input_names, (std::vector<std::string>{"u"}));
  ASSERT_EQ(compiled.columns.size(), 2 + model.cases.size());  // `first` is a var: no column
  EXPECT_EQ(compiled.columns[0].name, "x");
  EXPECT_EQ(compiled.columns[2].name, "out0");
  EXPECT_EQ(compiled.columns[2].source, runtime::ResultColumn::Source::Output);
  EXPECT_NE(compiled.code_owner, nullptr);
}

}  // namespace
}  // namespace cdpm::testing
