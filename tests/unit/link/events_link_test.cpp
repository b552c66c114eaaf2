// What a run may set in a model with events: a discrete's start value (in u,
// as an input's default), but never a relation's memory, which the run owns.

#include <gtest/gtest.h>

#include "compiler/link/link_application.h"

namespace cdpm::link {
namespace {

runtime::CompiledModel BallWithEvents() {
  runtime::CompiledModel model;
  model.parameter_names = {"g", "e"};
  model.unknown_names = {"h", "v"};
  model.input_names = {"bounces", "$crossing[0]", "mode[0]", "mode[1]", "$crossing[1]"};
  model.output_names = {"$crossing[0].g", "$crossing[1].g", "$when[0].condition"};
  model.discrete_inputs = {0, 2, 3};
  runtime::ZeroCrossing hit;
  hit.memory_input = 1;
  hit.function_output = 0;
  runtime::ZeroCrossing other;
  other.memory_input = 4;
  other.function_output = 1;
  model.crossings = {hit, other};
  return model;
}

TEST(EventSettables, ADiscretesStartGoesToItsSlotInU) {
  const runtime::CompiledModel model = BallWithEvents();
  const std::vector<Settable> bounces = FindSettable(model, "bounces");
  ASSERT_EQ(bounces.size(), 1u);
  EXPECT_EQ(bounces[0].kind, Settable::Kind::Input);
  EXPECT_EQ(bounces[0].index, 0u);
  const std::vector<Settable> mode = FindSettable(model, "mode");
  ASSERT_EQ(mode.size(), 2u);
  EXPECT_EQ(mode[0].index, 2u);
  EXPECT_EQ(mode[1].index, 3u);
}

TEST(EventSettables, TheRelationsMemoriesAndHiddenValuesAreNotSettable) {
  const runtime::CompiledModel model = BallWithEvents();
  EXPECT_TRUE(FindSettable(model, "$crossing[0]").empty());
  EXPECT_TRUE(FindSettable(model, "$crossing[1]").empty());
  EXPECT_TRUE(FindSettable(model, "$crossing").empty());
  EXPECT_TRUE(FindSettable(model, "$crossing[0].g").empty()) << "outputs are never settable";
  EXPECT_TRUE(FindSettable(model, "$when[0].condition").empty());
}

}  // namespace
}  // namespace cdpm::link
