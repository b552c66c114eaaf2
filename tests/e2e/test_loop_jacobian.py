"""Stiff solvers use the generated Jacobian through a solved algebraic loop.

The coupled rotary pendulum under SolverType ODE has a 2x2 linear loop in
dtheta.ddt and dphi.ddt. Rosenbrock4 and CvodeBDF must report Jacobian
evaluations (the runtime counts only the model's own Jacobian, never its
difference quotients), spend no more derivative evaluations than on the
hand-solved explicit model, which has no loop, and agree with it to 1e-6.
"""
import re

from e2e_support import Test, model, max_difference

COLUMNS = ["theta", "phi", "dtheta", "dphi", "tip_x"]
OPTIONS = ["--stop", "2", "--output-step", "0.01", "--rtol", "1e-10", "--atol", "1e-12", "--stats"]


def statistics(test, run, solver, what):
    match = re.search(rf"{solver}: steps (\d+), function evaluations (\d+), jacobian evaluations (\d+)", run.stderr)
    if not test.check(match is not None, f"{what}: statistics in {run.stderr[-600:]!r}"):
        return None
    return tuple(map(int, match.groups()))


test = Test()
for solver in ["Rosenbrock4", "CvodeBDF"]:
    explicit = test.run("run", model("pendulum_explicit.cdpm"), "--solver", solver, *OPTIONS)
    coupled = test.run("run", model("pendulum_coupled.cdpm"), "--solver-type", "ODE", "--solver", solver, *OPTIONS)
    if not (test.check_code(explicit, 0, f"explicit pendulum, {solver}")
            and test.check_code(coupled, 0, f"coupled pendulum, SolverType ODE, {solver}")):
        continue
    difference = max_difference(coupled.results(), explicit.results(), COLUMNS)
    test.check(difference <= 1e-6, f"{solver}: the loop form differs from the explicit one by {difference:.3g} > 1e-6")
    explicit_counts = statistics(test, explicit, solver, f"explicit, {solver}")
    coupled_counts = statistics(test, coupled, solver, f"coupled, {solver}")
    if explicit_counts is None or coupled_counts is None:
        continue
    steps, rhs, jacobians = coupled_counts
    test.check(jacobians > 0, f"{solver}: the generated Jacobian is used through the loop ({coupled_counts})")
    # A difference-quotient Jacobian would cost 4 more derivative evaluations each time.
    test.check(rhs <= 1.05 * explicit_counts[1],
               f"{solver}: {rhs} derivative evaluations against {explicit_counts[1]} for the explicit model")
test.finish()
