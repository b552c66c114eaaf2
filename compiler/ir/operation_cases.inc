// Included inside a switch over ir::Op: the case labels of every operation
// (every node kind but the leaves), for a switch that treats all operations
// alike through ir::Apply and lists the leaves itself, so that a new leaf is
// still flagged there and a new operation needs nothing.
#define CDPM_IR_LEAF(name, spelling)
#define CDPM_IR_OP(name, arity, spelling, result, derivative, builtin, min_arguments, max_arguments) \
  case ::cdpm::ir::Op::name:
#include "compiler/ir/ops.def"
#undef CDPM_IR_LEAF
#undef CDPM_IR_OP
