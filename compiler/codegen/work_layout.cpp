#include "compiler/codegen/work_layout.h"

#include <algorithm>
#include <initializer_list>

namespace cdpm::codegen {

namespace {

// The doubles one entry point's buffers take in the large region.
std::size_t LargeBuffers(std::initializer_list<std::size_t> buffers) {
  std::size_t total = 0;
  for (std::size_t doubles : buffers)
    if (!FitsOnStack(doubles)) total += doubles;
  return total;
}

}  // namespace

WorkLayout LayOutWork(const ModelPlan& plan) {
  WorkLayout layout;
  for (const std::vector<Step>* group : {&plan.initialize, &plan.evaluate, &plan.jacobian})
    for (const Step& step : *group)
      if (step.kind == Step::Kind::Loop && step.loop->mode == LoopSolve::Mode::Newton &&
          layout.guess_offset.try_emplace(step.loop->id, layout.guess_count).second)
        layout.guess_count += step.loop->members.size();
  // The buffers each entry point asks for (ir_emitter.cpp): initialize a yp
  // when given none, the evaluation its scratch, a Jacobian its residual,
  // outputs, scratch and (dense) its nonzeros.
  const runtime::CompiledModel& shell = plan.shell;
  std::size_t large = std::max(LargeBuffers({shell.unknown_count}), LargeBuffers({plan.scratch_count}));
  if (plan.has_jacobian)
    large = std::max(large, LargeBuffers({shell.jacobian_pattern.nonzeros(), shell.unknown_count, shell.output_count,
                                          plan.scratch_count}));
  layout.size = layout.guess_count + large;
  return layout;
}

}  // namespace cdpm::codegen
