"""Index-1 DAEs solved as ODEs (SolverType ODE, issue 16 §3).

The Cartesian pendulum at index 1 under CvodeBDF, Rosenbrock4, RungeKutta4 and
DormandPrince against the angle ODE theta'' = -(g/L) sin(theta), integrated
here by classic Runge-Kutta at h = 1e-4 (3e-14 from the Jacobi elliptic closed
form over 2 s); its force lam against m (L theta'^2 + g cos(theta)) / L; the
drift of x^2 + y^2 - L^2 that the index-1 form allows, bounded at t = 10.
SolverType Auto with --solver CvodeBDF takes the same route, with its note.
The power-system example, a DAE with a nonlinear algebraic block of eight,
under IDA and under the ODE route, agreeing to the solvers' tolerance. The
start guess of an algebraic picks the root Newton finds.
"""
import math

from e2e_support import Test, model

G, L, M = 9.81, 1.0, 1.0
H, OUTPUT_STEP = 1e-4, 0.01
TIGHT = ["--rtol", "1e-10", "--atol", "1e-12"]


def angle_reference(stop):
    """theta and theta' at every output step from 0 to `stop`, theta(0) = pi/2 (x = L, y = 0) at rest."""
    def f(theta, omega):
        return omega, -(G / L) * math.sin(theta)
    theta, omega = math.pi / 2, 0.0
    rows = [(theta, omega)]
    per_output = round(OUTPUT_STEP / H)
    for n in range(1, round(stop / H) + 1):
        k1 = f(theta, omega)
        k2 = f(theta + H / 2 * k1[0], omega + H / 2 * k1[1])
        k3 = f(theta + H / 2 * k2[0], omega + H / 2 * k2[1])
        k4 = f(theta + H * k3[0], omega + H * k3[1])
        theta += H / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        omega += H / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        if n % per_output == 0:
            rows.append((theta, omega))
    return rows


test = Test()
PENDULUM = model("pendulum_index1.cdpm")
NOTE = ("SolverType ODE: DAE model 'Pendulum1' is solved as an ODE: inside each evaluation of EvaluateDiffEquations, "
        "'vx.ddt', 'vy.ddt', 'lam' are solved exactly (a linear block of 3, by symbolic elimination)")

reference = angle_reference(2)
cases = [
    ("CvodeBDF", TIGHT),
    ("Rosenbrock4", TIGHT),
    ("DormandPrince", TIGHT),
    ("RungeKutta4", ["--step", "0.0005"]),
]
for solver, options in cases:
    run = test.run("run", PENDULUM, "--solver-type", "ODE", "--solver", solver, "--stop", "2",
                   "--output-step", str(OUTPUT_STEP), *options)
    if not test.check_code(run, 0, f"{solver}: the index-1 pendulum as an ODE"):
        continue
    test.check(NOTE in run.stderr, f"{solver}: the note {NOTE!r} in {run.stderr!r}")
    results = run.results()
    test.check(results.names == ["time", "x", "y", "vx", "vy", "lam"], f"{solver}: columns {results.names}")
    if not test.check(len(results.rows) == len(reference), f"{solver}: {len(results.rows)} rows"):
        continue
    position = force = 0.0
    for (theta, omega), x, y, lam in zip(reference, results.column("x"), results.column("y"), results.column("lam")):
        position = max(position, abs(x - L * math.sin(theta)), abs(y + L * math.cos(theta)))
        force = max(force, abs(lam - M * (L * omega ** 2 + G * math.cos(theta)) / L))
    test.check(position <= 1e-7, f"{solver}: the position differs from the angle ODE's by {position:.3g}")
    test.check(force <= 1e-6, f"{solver}: lam differs from m (L theta'^2 + g cos theta) / L by {force:.3g}")

# The index-1 form keeps only the twice-differentiated constraint: the
# position constraint drifts, slowly at this tolerance (3.5e-10 measured).
run = test.run("run", PENDULUM, "--solver-type", "ODE", "--solver", "CvodeBDF", "--stop", "10", "--output-step", "10",
               *TIGHT)
if test.check_code(run, 0, "CvodeBDF to t = 10"):
    results = run.results()
    x, y = results.column("x")[-1], results.column("y")[-1]
    test.check(abs(x * x + y * y - L * L) <= 1e-8, f"x^2 + y^2 - L^2 = {x * x + y * y - L * L:.3g} at t = 10")

# SolverType Auto with an ODE algorithm named: the same route, the same numbers, and a note.
auto = test.run("run", PENDULUM, "--solver", "CvodeBDF", "--stop", "1", *TIGHT)
explicit = test.run("run", PENDULUM, "--solver-type", "ODE", "--solver", "CvodeBDF", "--stop", "1", *TIGHT)
if test.check_code(auto, 0, "Auto with --solver CvodeBDF") and test.check_code(explicit, 0, "ODE with CvodeBDF"):
    test.check(auto.stdout == explicit.stdout, "Auto with --solver CvodeBDF computes what SolverType ODE does")
    test.check("cdpm: note: SolverType Auto with the ODE algorithm 'CvodeBDF': model 'Pendulum1' is solved as an "
               "ODE, as with --solver-type ODE" in auto.stderr, f"the Auto note: {auto.stderr!r}")
    test.check(NOTE in auto.stderr, "Auto with --solver CvodeBDF: the block note")

# A DAE example under IDA and as an ODE: the same solution to the tolerance.
POWER = model("../../../examples/power_system/generator_swing.cdpm")
ida = test.run("run", POWER, *TIGHT, "--output-step", "0.1")
ode = test.run("run", POWER, "--solver-type", "ODE", "--solver", "CvodeBDF", *TIGHT, "--output-step", "0.1")
if test.check_code(ida, 0, "generator_swing under IDA") and test.check_code(ode, 0, "generator_swing as an ODE"):
    a, b = ida.results(), ode.results()
    test.check(a.names == b.names, f"the same columns: {a.names} and {b.names}")
    test.check("a nonlinear block of 8" in ode.stderr, f"the generator's network is one Newton block: {ode.stderr!r}")
    worst = 0.0
    for name in a.names[1:]:
        for u, v in zip(a.column(name), b.column(name)):
            worst = max(worst, abs(u - v) / max(1.0, abs(u)))
    test.check(worst <= 1e-6, f"generator_swing: IDA and the ODE route differ by {worst:.3g} (relative)")

# The algebraic's start is Newton's first guess: each sign picks its root.
ROOT = model("dae_root.cdpm")
for guess, z_end in [(1, 2 - 0.05 * 2), (-1, -(2 + 0.05 * 2))]:
    run = test.run("run", ROOT, "--solver-type", "ODE", "--solver", "DormandPrince", "--stop", "2", "--output-step", "2",
                   "--param", f"guess={guess}", *TIGHT)
    if test.check_code(run, 0, f"DaeRoot from guess {guess}"):
        results = run.results()
        test.check_close(results.column("z")[0], 2.0 if guess > 0 else -2.0, 1e-12, f"guess {guess}: z(0)")
        test.check_close(results.column("z")[-1], z_end, 1e-9, f"guess {guess}: z(2)")
        test.check_close(results.column("x")[-1], z_end ** 2, 1e-9, f"guess {guess}: x(2)")
run = test.run("run", ROOT, "--solver-type", "ODE", "--param", "guess=0")
test.check_code(run, 3, "from guess 0, Newton's matrix 2z is singular")

test.finish()
