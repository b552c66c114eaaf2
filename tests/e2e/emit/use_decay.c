/* Links the object from `cdpm emit --obj` without the JIT, as docs/abi.md
   describes: integrates x' = -k x by classic Runge-Kutta and compares with
   2 exp(-k t). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "cdpm/model_abi.h"

extern const int64_t cdpm_Decay_unknown_count, cdpm_Decay_parameter_count, cdpm_Decay_parameter_storage;
extern const int64_t cdpm_Decay_output_count, cdpm_Decay_work_size;
extern const char* const cdpm_Decay_unknown_names[];
cdpm_initialize_fn cdpm_Decay_initialize;
cdpm_ode_rhs_fn cdpm_Decay_ode_rhs;
cdpm_ode_jacobian_fn cdpm_Decay_ode_jacobian;

static int fail(const char* what) {
  fprintf(stderr, "use_decay: %s\n", what);
  return 1;
}

int main(void) {
  /* No loop and small buffers: the model needs no work memory. */
  if (cdpm_Decay_unknown_count != 1 || cdpm_Decay_parameter_count != 1 || cdpm_Decay_output_count != 1 ||
      cdpm_Decay_work_size != 0)
    return fail("unexpected counts");
  double* const work = NULL;
  if (strcmp(cdpm_Decay_unknown_names[0], "x") != 0 || cdpm_Decay_unknown_names[1] != NULL)
    return fail("unexpected unknown names");
  double p[8] = {0}, y[1], yp[1], u[1], out[1], k1[1], k2[1], k3[1], k4[1], stage[1];
  if (cdpm_Decay_parameter_storage > 8) return fail("too many parameter slots");
  if (cdpm_Decay_initialize(p, y, yp, u, NULL, work) != 0) return fail("initialize failed");
  if (p[0] != 0.5 || y[0] != 2.0) return fail("unexpected start values");
  const double h = 1e-3;
  double t = 0;
  for (int step = 0; step < 1000; ++step) {
    if (cdpm_Decay_ode_rhs(t, y, p, u, k1, out, work) != 0) return fail("rhs failed");
    stage[0] = y[0] + h / 2 * k1[0];
    cdpm_Decay_ode_rhs(t + h / 2, stage, p, u, k2, out, work);
    stage[0] = y[0] + h / 2 * k2[0];
    cdpm_Decay_ode_rhs(t + h / 2, stage, p, u, k3, out, work);
    stage[0] = y[0] + h * k3[0];
    cdpm_Decay_ode_rhs(t + h, stage, p, u, k4, out, work);
    y[0] += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    t += h;
  }
  double exact = 2 * exp(-0.5 * 1.0);
  if (fabs(y[0] - exact) > 1e-12) return fail("x(1) differs from 2 exp(-0.5)");
  cdpm_Decay_ode_rhs(t, y, p, u, k1, out, work);
  if (fabs(out[0] - exact / 2) > 1e-12) return fail("output half differs from x / 2");
  double jacobian[1];
  if (cdpm_Decay_ode_jacobian(t, y, p, u, jacobian, work) != 0 || jacobian[0] != -0.5) return fail("jacobian is not -k");
  printf("x(1) = %.17g, exact %.17g\n", y[0], exact);
  return 0;
}
