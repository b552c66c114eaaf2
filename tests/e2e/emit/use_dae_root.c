/* Links the ODE form of a DAE (`cdpm emit --solver-type ODE --obj`): y holds
   the state x, `out` the algebraic z, which each ode_rhs solves by Newton from
   its start guess. initialize writes that guess from the parameter `guess`, so
   the two signs of guess give the two roots of z^2 = x:
   z = 2 - 0.05 t and z = -(2 + 0.05 t), x = z^2. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "cdpm/model_abi.h"

extern const int64_t cdpm_DaeRoot_parameter_storage, cdpm_DaeRoot_unknown_count, cdpm_DaeRoot_output_count;
extern const int64_t cdpm_DaeRoot_work_size, cdpm_DaeRoot_is_dae;
extern const char* const cdpm_DaeRoot_output_names[];
cdpm_initialize_fn cdpm_DaeRoot_initialize;
cdpm_ode_rhs_fn cdpm_DaeRoot_ode_rhs;

static int fail(const char* what) {
  fprintf(stderr, "use_dae_root: %s\n", what);
  return 1;
}

/* Classic Runge-Kutta to t = 2; returns 0 when x and z match the closed form of its branch. */
static int run(double guess, double sign) {
  double p[8] = {guess}, y[1], u[1], out[1], k[4], stage;
  double* work = calloc((size_t)cdpm_DaeRoot_work_size, sizeof(double));
  if (work == NULL) return fail("no memory");
  unsigned char preset[2] = {1, 0}; /* [parameters | unknowns]: guess is given */
  if (cdpm_DaeRoot_initialize(p, y, NULL, u, preset, work) != CDPM_MODEL_OK) return fail("initialize failed");
  const double h = 1e-3;
  for (int n = 0; n < 2000; ++n) {
    const double t = n * h;
    int status = cdpm_DaeRoot_ode_rhs(t, y, p, u, &k[0], out, work);
    stage = y[0] + h / 2 * k[0];
    status |= cdpm_DaeRoot_ode_rhs(t + h / 2, &stage, p, u, &k[1], out, work);
    stage = y[0] + h / 2 * k[1];
    status |= cdpm_DaeRoot_ode_rhs(t + h / 2, &stage, p, u, &k[2], out, work);
    stage = y[0] + h * k[2];
    status |= cdpm_DaeRoot_ode_rhs(t + h, &stage, p, u, &k[3], out, work);
    if (status != CDPM_MODEL_OK) return fail("ode_rhs failed");
    y[0] += h / 6 * (k[0] + 2 * k[1] + 2 * k[2] + k[3]);
  }
  if (cdpm_DaeRoot_ode_rhs(2, y, p, u, &k[0], out, work) != CDPM_MODEL_OK) return fail("ode_rhs failed at the end");
  free(work);
  const double z = sign > 0 ? 2 - 0.05 * 2 : -(2 + 0.05 * 2);
  printf("guess %g: x(2) = %.17g (exactly %.17g), z = %.17g (exactly %.17g)\n", guess, y[0], z * z, out[0], z);
  if (fabs(y[0] - z * z) > 1e-10 || fabs(out[0] - z) > 1e-10) return fail("not the root the guess picks");
  return 0;
}

int main(void) {
  if (cdpm_DaeRoot_is_dae != 0 || cdpm_DaeRoot_unknown_count != 1 || cdpm_DaeRoot_output_count != 1 ||
      cdpm_DaeRoot_parameter_storage > 8)
    return fail("unexpected counts");
  if (cdpm_DaeRoot_output_names[0] == NULL || cdpm_DaeRoot_output_names[0][0] != 'z' ||
      cdpm_DaeRoot_output_names[1] != NULL)
    return fail("out is not the algebraic z");
  return run(1, 1) || run(-1, -1);
}
