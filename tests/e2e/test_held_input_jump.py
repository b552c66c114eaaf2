"""A held input that jumps is a discontinuity the history of CVODE's and
IDA's methods does not know: before the fix CvodeBDF and IDA failed there
with "error test failures" at any tolerance. A coil i' = (v - R i)/L driven
by a Step from 200 V to -5000 V at t = 0.02 must run through the jump on both
CVODE methods, and on IDA written with an algebraic w = v, and follow the
closed form i = v/R + (i0 - v/R) e^{-R (t - t0)/L} on each side of it."""
import math

from e2e_support import Test, Results

MODEL = """
import "std/blocks.cdpm";
model Coil { parameter R = 1.2, L = 0.0025; input v = 0; state i = 0; equations { i.ddt = (v - R*i)/L; } }
application Jump { TimeStep = 1e-5; fs = 1000; StopTime = 0.05; integrator CvodeBDF { RelativeTolerance = 1e-8; }
  component src : Step { t_step = 0.02; before = 200; after = -5000; }
  component coil : Coil { }
  connect src.y -> coil.v; }
"""
DAE_MODEL = """
import "std/blocks.cdpm";
model Coil { parameter R = 1.2, L = 0.0025; input v = 0; state i = 0; algebraic w = 0;
  equations { i.ddt = (w - R*i)/L; w.residual = w - v; } }
application Jump { TimeStep = 1e-5; fs = 1000; StopTime = 0.05; integrator IDA { RelativeTolerance = 1e-8; }
  component src : Step { t_step = 0.02; before = 200; after = -5000; }
  component coil : Coil { SolverType = DAE; }
  connect src.y -> coil.v; }
"""
R, L, T0, V1, V2 = 1.2, 0.0025, 0.02, 200.0, -5000.0


def current(t):
    before = V1 / R * (1 - math.exp(-R * min(t, T0) / L))
    if t <= T0:
        return before
    return V2 / R + (before - V2 / R) * math.exp(-R * (t - T0) / L)


test = Test()

def write(text):
    path = test.temporary_path(".cdpm")
    with open(path, "w") as handle:
        handle.write(text)
    return path


ode, dae = write(MODEL), write(DAE_MODEL)
for solver, path in [("CvodeBDF", ode), ("CvodeAdams", ode), ("IDA", dae)]:
    run = test.run("run", path, "--solver", solver)
    if not test.check_code(run, 0, f"{solver}: runs through the jump"):
        continue
    results = Results(run.stdout)
    column = results.names.index("coil.i")
    worst = max(abs(row[column] - current(row[0])) for row in results.rows)
    test.check(len(results.rows) == 51, f"{solver}: a row every 1 ms ({len(results.rows)})")
    test.check(worst <= 1e-5 * abs(V2 / R), f"{solver}: the closed form on both sides of the jump, worst {worst:.3g} A")
test.finish()
