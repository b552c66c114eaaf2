#pragma once

// Where generated code keeps what outlives a call or does not fit on the
// stack: the instance's work memory (docs/abi.md). Every module of a model
// derives the same layout from the plan.
//
//   [0, guess_count)            the Newton start guesses, loop after loop
//   [guess_count, size)         each entry point's buffers larger than
//                               kStackBufferLimit doubles, one after another;
//                               entry points reuse the region, so it is as
//                               large as the largest entry point needs

#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "compiler/codegen/model_plan.h"

namespace cdpm::codegen {

// Work buffers up to this many doubles live on the stack of the entry point.
inline constexpr std::size_t kStackBufferLimit = 16384;

inline bool FitsOnStack(std::size_t doubles) { return doubles <= kStackBufferLimit; }

struct WorkLayout {
  std::unordered_map<std::uint32_t, std::size_t> guess_offset;  // by LoopSolve::id, Newton loops only
  std::size_t guess_count = 0;
  std::size_t size = 0;  // CompiledModel::work_size
};

WorkLayout LayOutWork(const ModelPlan& plan);

}  // namespace cdpm::codegen
