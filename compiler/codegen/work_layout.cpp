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
  layout.guess_count = plan.guess_count;
  std::size_t largest_loop = 0;
  for (const runtime::NewtonLoop& loop : plan.shell.newton_loops) largest_loop = std::max(largest_loop, loop.members.size());
  layout.report_offset = layout.guess_count;
  if (!plan.shell.newton_loops.empty()) layout.report_size = runtime::kLoopReportHeader + 2 * largest_loop;
  layout.large_offset = layout.report_offset + layout.report_size;
  // The buffers each entry point asks for (ir_emitter.cpp): initialize a yp
  // when given none, the evaluation its scratch, a Jacobian its residual,
  // outputs, scratch and (dense) its nonzeros.
  const runtime::CompiledModel& shell = plan.shell;
  std::size_t large = std::max(LargeBuffers({shell.unknown_count}), LargeBuffers({plan.scratch_count}));
  if (plan.has_jacobian)
    large = std::max(large, LargeBuffers({shell.jacobian_pattern.nonzeros(), shell.unknown_count, shell.output_count,
                                          plan.scratch_count}));
  layout.size = layout.large_offset + large;
  return layout;
}

}  // namespace cdpm::codegen
