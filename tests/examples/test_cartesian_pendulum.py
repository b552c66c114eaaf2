"""Cartesian pendulum, index 3 (examples/robotics/cartesian_pendulum.cdpm).

Checks: `check --json` reports index 3, the constraint differentiated twice
and the velocity equations once, and two state sets of one state each; run
for 10 s through the horizontal and the bottom many times, with IDA at rtol
1e-8 and on the ODE route with CvodeBDF and Rosenbrock4, the rod length
|x^2 + y^2 - L^2| stays below 1e-7 at every row and the angle atan2(x, -y)
matches the angle ODE theta'' = -(g/L) sin(theta) solved by SciPy
(reference/cartesian_pendulum.py) to 1e-5 at t = 1, ..., 10.
"""
import math

from cdpm_harness import main

# t: (theta, x, y) from reference/cartesian_pendulum.py
REFERENCE = {
    1: (-1.4050273115247884, -0.9862917511318735, -0.16501085312555172),
    2: (0.9166475896631618, 0.7935661953432711, -0.6084839304438575),
    3: (-0.1775836983041005, -0.17665178992264932, -0.9842734097379265),
    4: (-0.6157410432329476, -0.57756362824872, -0.8163456714677763),
    5: (1.229451811485532, 0.9423054350438064, -0.33475433841386265),
    6: (-1.5390945241970917, -0.9994975399393492, -0.03169649279003983),
    7: (1.518231340282597, 0.998618779175474, -0.052540782998407885),
    8: (-1.167718275733012, -0.9198579831076398, -0.39225156585174414),
    9: (0.5217219123605737, 0.4983737090573392, -0.866962309515489),
    10: (0.27868067357029846, 0.2750874625764202, -0.9614192050990382),
}


def check_run(test, example, label, *args):
    table = test.run(example, *args)
    test.expect_all(f"{label}: |x^2 + y^2 - L^2| < 1e-7 at every row", table.column("pendulum.rod_error"),
                    lambda value: abs(value) < 1e-7, "exceed 1e-7")
    times = table.column("time")
    xs, ys = table.column("pendulum.x"), table.column("pendulum.y")
    for t, (theta, _, _) in REFERENCE.items():
        row = min(range(len(times)), key=lambda k: abs(times[k] - t))
        test.expect_close(f"{label}: time of row {row}", times[row], float(t), atol=1e-9)
        test.expect_close(f"{label}: theta({t})", math.atan2(xs[row], -ys[row]), theta, atol=1e-5)


def body(test):
    example = "examples/robotics/cartesian_pendulum.cdpm"
    models, _ = test.check(example)
    test.expect_model(models, "CartesianPendulum", "DAE", states=["x", "y", "vx", "vy"], algebraics=["lam"])
    reduction = models.get("CartesianPendulum", {}).get("index_reduction", {})
    test.expect("index 3", reduction.get("index") == 3, f"got {reduction.get('index')}")
    times = {entry["equation"]: entry["times"] for entry in reduction.get("differentiated", [])}
    test.expect("differentiated equations", times == {"x.ddt = vx": 1, "y.ddt = vy": 1,
                                                      "lam.residual = x^2 + y^2 - L^2": 2}, f"got {times}")
    sets = reduction.get("state_sets", [])
    test.expect("two state sets of one state", [s["states"] for s in sets] == [1, 1], f"got {sets}")

    check_run(test, example, "IDA")
    check_run(test, example, "CvodeBDF", "--solver-type", "ODE", "--solver", "CvodeBDF", "--rtol", "1e-8",
              "--atol", "1e-10")
    check_run(test, example, "Rosenbrock4", "--solver-type", "ODE", "--solver", "Rosenbrock4", "--rtol", "1e-8",
              "--atol", "1e-10")


main("Cartesian pendulum example", body)
