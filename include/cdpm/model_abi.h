/* The C ABI of generated model code: what `cdpm emit --obj` exports and what
   the JIT hands the runtime. docs/abi.md describes every symbol, the argument
   layout, the work memory and the threading rules. C and C++.

   Each entry point returns a cdpm_model_status. Every one takes `work`, the
   caller's instance's own work memory of the model's work_size doubles
   (`cdpm_<Model>_work_size`): Newton start guesses of the loops solved inside
   the evaluation, the report a failing loop leaves (its number, iterations,
   members and residuals; docs/abi.md), then room for buffers too large for
   the stack. It is zero-filled when allocated and belongs to one instance;
   calls with different work memory may run at once on different threads. A
   call's results depend only on its arguments and that memory. */

#ifndef CDPM_MODEL_ABI_H
#define CDPM_MODEL_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum cdpm_model_status {
  CDPM_MODEL_OK = 0,
  CDPM_MODEL_LOOP_SOLVE_FAILED = 1, /* Newton on an algebraic loop did not converge (its report is in `work`) */
  CDPM_MODEL_SINGULAR_LOOP = 2,     /* a loop's matrix is singular at this point */
  CDPM_MODEL_NON_FINITE = 3         /* a derivative, residual or output is NaN or infinite (set by the runtime) */
} cdpm_model_status;

/* Fills, in order, every parameter whose preset flag is 0 (defaults may read
   earlier parameters), the derived parameter slots p[parameter_count...],
   then y, yp and u entries whose preset flag is 0, sets the Newton start
   guesses in `work` to the loop members' start values (0 where none is
   given) and clears the failure report. `preset` is laid out as
   [parameters | unknowns | inputs]; null means no flag is set. `yp` may be null. */
typedef int cdpm_initialize_fn(double* p, double* y, double* yp, double* u, const unsigned char* preset,
                               double* work);
/* ydot = f(t, y), and the outputs. */
typedef int cdpm_ode_rhs_fn(double t, const double* y, const double* p, const double* u, double* ydot, double* out,
                            double* work);
/* res = F(t, y, yp), and the outputs. */
typedef int cdpm_dae_residual_fn(double t, const double* y, const double* yp, const double* p, const double* u,
                                 double* res, double* out, double* work);
/* Dense Jacobians are column-major, n x n: df/dy, or dF/dy + cj dF/dyp. */
typedef int cdpm_ode_jacobian_fn(double t, const double* y, const double* p, const double* u, double* jac,
                                 double* work);
typedef int cdpm_dae_jacobian_fn(double t, const double* y, const double* yp, const double* p, const double* u,
                                 double cj, double* jac, double* work);
/* Sparse Jacobians take the same arguments and write the nonzeros, in the
   order of the compressed-column pattern cdpm_<Model>_jacobian_column_starts
   and _row_indices, to `jac`. */
typedef cdpm_ode_jacobian_fn cdpm_ode_sparse_jacobian_fn;
typedef cdpm_dae_jacobian_fn cdpm_dae_sparse_jacobian_fn;

#ifdef __cplusplus
}
#endif

#endif /* CDPM_MODEL_ABI_H */
