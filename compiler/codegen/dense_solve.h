#pragma once

// Solves a * x = b in place (b becomes x) by LU with partial pivoting; `a` is
// row-major n x n and is overwritten, and b holds `columns` right-hand sides
// of n entries each, one after another, which share the one factorisation.
// Returns 0, or kModelSingularLoop (2) when a pivot is zero or not finite.
// Generated loop solvers and loop sensitivities call it.

extern "C" int cdpm_solve_dense(int n, int columns, double* a, double* b);
