#pragma once

// Where generated code keeps what outlives a call or does not fit on the
// stack: the instance's work memory (docs/abi.md). Every module of a model
// derives the same layout from the plan.
//
//   [0, guess_count)            the Newton start guesses, loop after loop
//                               (LoopSolve::guess_offset)
//   [report_offset, +report_size)  a failing Newton loop's report: its
//                               number + 1 (0: none), the iterations done,
//                               whether the line search stalled, the members
//                               at the last iterate, their residuals there
//                               (runtime::kLoopReportHeader)
//   [large_offset, size)        each entry point's buffers larger than
//                               kStackBufferLimit doubles, one after another;
//                               entry points reuse the region, so it is as
//                               large as the largest entry point needs

#include <cstddef>
#include <cstdint>

#include "compiler/codegen/model_plan.h"

namespace cdpm::codegen {

// Work buffers up to this many doubles live on the stack of the entry point.
inline constexpr std::size_t kStackBufferLimit = 16384;

inline bool FitsOnStack(std::size_t doubles) { return doubles <= kStackBufferLimit; }

struct WorkLayout {
  std::size_t guess_count = 0;
  std::size_t report_offset = 0, report_size = 0;  // no report without Newton loops
  std::size_t large_offset = 0;
  std::size_t size = 0;  // CompiledModel::work_size
};

WorkLayout LayOutWork(const ModelPlan& plan);

}  // namespace cdpm::codegen
