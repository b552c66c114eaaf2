/* Links the ODE form of a nonlinear loop (`cdpm emit --solver-type ODE --obj`),
   whose Newton solve calls cdpm_solve_dense from libcdpm_codegen_support.a.
   Two instances with their own work memory, one with c = 0.5 and one with
   c = 0.9, are advanced by classic Runge-Kutta turn about; each must end bit
   for bit where it ends when advanced alone, and its loop must be solved:
   rate = c sin(rate) - x. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cdpm/model_abi.h"

extern const int64_t cdpm_FrictionLoop_parameter_storage, cdpm_FrictionLoop_unknown_count;
extern const int64_t cdpm_FrictionLoop_output_count, cdpm_FrictionLoop_work_size, cdpm_FrictionLoop_is_dae;
extern const int64_t cdpm_FrictionLoop_newton_loop_count, cdpm_FrictionLoop_newton_loop_sizes[],
    cdpm_FrictionLoop_loop_report_offset;
extern const char* const cdpm_FrictionLoop_newton_loop_members[];
extern const char* const cdpm_FrictionLoop_newton_loop_guesses[];
cdpm_initialize_fn cdpm_FrictionLoop_initialize;
cdpm_ode_rhs_fn cdpm_FrictionLoop_ode_rhs;

enum { kSteps = 2000 };

typedef struct {
  double p[8], y[1], yp[1], u[1], out[1];
  double* work;
} Instance;

static int fail(const char* what) {
  fprintf(stderr, "use_friction: %s\n", what);
  return 1;
}

static int start(Instance* instance, double c) {
  instance->work = calloc((size_t)cdpm_FrictionLoop_work_size, sizeof(double));
  if (instance->work == NULL) return CDPM_MODEL_SINGULAR_LOOP;
  unsigned char preset[2] = {1, 0}; /* [parameters | unknowns]: c is given */
  instance->p[0] = c;
  return cdpm_FrictionLoop_initialize(instance->p, instance->y, instance->yp, instance->u, preset, instance->work);
}

static int rhs(Instance* instance, double t, const double* y, double* ydot) {
  return cdpm_FrictionLoop_ode_rhs(t, y, instance->p, instance->u, ydot, instance->out, instance->work);
}

static int step(Instance* instance, double t, double h) {
  double k1, k2, k3, k4, stage;
  int status = rhs(instance, t, instance->y, &k1);
  stage = instance->y[0] + h / 2 * k1;
  status |= rhs(instance, t + h / 2, &stage, &k2);
  stage = instance->y[0] + h / 2 * k2;
  status |= rhs(instance, t + h / 2, &stage, &k3);
  stage = instance->y[0] + h * k3;
  status |= rhs(instance, t + h, &stage, &k4);
  instance->y[0] += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  return status;
}

int main(void) {
  if (cdpm_FrictionLoop_is_dae != 0 || cdpm_FrictionLoop_unknown_count != 1 || cdpm_FrictionLoop_output_count != 1 ||
      cdpm_FrictionLoop_parameter_storage > 8)
    return fail("unexpected counts");
  /* The loop's two members, x.ddt and force, each keep a Newton start guess;
     then the report of a failure: 3 header values, a value and a residual each. */
  if (cdpm_FrictionLoop_work_size != 2 + 3 + 2 * 2 || cdpm_FrictionLoop_loop_report_offset != 2)
    return fail("the work memory is not the loop's two guesses and its failure report");
  /* What a failure message names: the members and the declarations that give their guesses. */
  if (cdpm_FrictionLoop_newton_loop_count != 1 || cdpm_FrictionLoop_newton_loop_sizes[0] != 2 ||
      strcmp(cdpm_FrictionLoop_newton_loop_members[0], "x.ddt") != 0 ||
      strcmp(cdpm_FrictionLoop_newton_loop_members[1], "force") != 0 ||
      cdpm_FrictionLoop_newton_loop_members[2] != NULL ||
      strcmp(cdpm_FrictionLoop_newton_loop_guesses[1], "var force(start = ...)") != 0)
    return fail("the loop's metadata does not name its members and their guesses");
  const double h = 1e-3, c[2] = {0.5, 0.9};
  Instance together[2], alone[2];
  for (int k = 0; k < 2; ++k)
    if (start(&together[k], c[k]) != CDPM_MODEL_OK || start(&alone[k], c[k]) != CDPM_MODEL_OK)
      return fail("initialize failed");
  for (int n = 0; n < kSteps; ++n)
    for (int k = 0; k < 2; ++k)
      if (step(&together[k], n * h, h) != CDPM_MODEL_OK) return fail("rhs failed, turn about");
  for (int k = 0; k < 2; ++k)
    for (int n = 0; n < kSteps; ++n)
      if (step(&alone[k], n * h, h) != CDPM_MODEL_OK) return fail("rhs failed, alone");
  for (int k = 0; k < 2; ++k) {
    if (together[k].y[0] != alone[k].y[0]) return fail("an instance advanced turn about differs from itself alone");
    double ydot;
    if (rhs(&together[k], kSteps * h, together[k].y, &ydot) != CDPM_MODEL_OK) return fail("rhs failed at the end");
    const double rate = together[k].out[0];
    if (fabs(rate - (c[k] * sin(rate) - together[k].y[0])) > 1e-12) return fail("the loop is not solved");
    printf("c = %g: x(%g) = %.17g, rate %.17g\n", c[k], kSteps * h, together[k].y[0], rate);
    free(together[k].work);
    free(alone[k].work);
  }
  if (together[0].y[0] == together[1].y[0]) return fail("the two parameters gave the same result");
  return 0;
}
