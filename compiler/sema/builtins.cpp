#include "compiler/sema/builtins.h"

namespace cdpm::sema {
namespace {

using ir::Op;

// Every operation of compiler/ir/ops.def that has a language name.
constexpr Builtin kBuiltins[] = {
#define CDPM_IR_LEAF(name, spelling)
#define CDPM_IR_OP(name, arity, spelling, result, derivative, builtin, min_arguments, max_arguments) \
  {builtin, Op::name, min_arguments, max_arguments},
#include "compiler/ir/ops.def"
#undef CDPM_IR_LEAF
#undef CDPM_IR_OP
};

}  // namespace

std::optional<Builtin> FindBuiltin(std::string_view name) {
  for (const Builtin& builtin : kBuiltins) {
    if (!builtin.name.empty() && builtin.name == name) return builtin;
  }
  return std::nullopt;
}

bool IsBuiltinName(std::string_view name) { return name == kPreName || FindBuiltin(name).has_value(); }

std::vector<std::string> BuiltinNames() {
  std::vector<std::string> names{std::string(kPreName)};
  for (const Builtin& builtin : kBuiltins) {
    if (!builtin.name.empty()) names.emplace_back(builtin.name);
  }
  return names;
}

}  // namespace cdpm::sema
