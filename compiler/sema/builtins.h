#pragma once

// The built-in functions of the language (§5) and the IR operations they lower
// to, as compiler/ir/ops.def declares them.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/ir/expr_graph.h"

namespace cdpm::sema {

struct Builtin {
  std::string_view name;
  ir::Op op;
  int min_arguments;
  int max_arguments;  // -1: no upper bound (min and max chain their arguments)
};

std::optional<Builtin> FindBuiltin(std::string_view name);
// `pre(y)` is built in too, with no operation of its own: sema lowers it to y.
inline constexpr std::string_view kPreName = "pre";
bool IsBuiltinName(std::string_view name);  // a builtin function or pre
std::vector<std::string> BuiltinNames();

}  // namespace cdpm::sema
