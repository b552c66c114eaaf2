#pragma once

// The matrix of an algebraic loop z = h(z, ...) over its members z:
// I - dh/dz, the coefficients of z - h(z) (exact when h is affine in z), the
// Jacobian of the Newton residual z - h(z), and the matrix of the loop's
// sensitivities dz/dy = (I - dh/dz)^-1 dh/dy. Analysis plans the loop solve
// with it and code generation the sensitivities; the DAE form has no block
// matrix (IDA's Jacobian is dF/dy + cj dF/dyp, residual by residual). A block
// of residual equations F(w) = 0 (a DAE solved as an ODE) has the matrix
// dF/dw in both roles: Newton's Jacobian and dw/dy = -(dF/dw)^-1 dF/dy.

#include <cstdint>
#include <span>
#include <vector>

#include "compiler/symbolic/differentiate.h"

namespace cdpm::symbolic {

// An entry of a sparse matrix over a loop's members, row and column being
// positions in its member list.
struct MatrixEntry {
  std::uint32_t row = 0;
  std::uint32_t col = 0;
  ir::ExprId value = ir::kNoExpr;
};

// Row by row, columns ascending: an entry for each member that rhs[row]
// reads, and the diagonal always. `members` are the members' leaf nodes.
std::vector<MatrixEntry> IdentityMinusJacobian(Engine& engine, std::span<const ir::ExprId> rhs,
                                               std::span<const ir::ExprId> members);

// dF/dw for residuals F over members w, with the same pattern: an entry for
// each member residuals[row] reads, and the diagonal always.
std::vector<MatrixEntry> ResidualJacobian(Engine& engine, std::span<const ir::ExprId> residuals,
                                          std::span<const ir::ExprId> members);

}  // namespace cdpm::symbolic
