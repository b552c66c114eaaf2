"""Double pendulum in Cartesian coordinates, index 3 (examples/robotics/double_pendulum.cdpm).

Checks against laws the solution must obey: both rod lengths at every row,
energy conservation (no friction), and the velocity constraints
x1 u1 + y1 v1 = 0 and (x2 - x1)(u2 - u1) + (y2 - y1)(v2 - v1) = 0 from the rows.
"""
from cdpm_harness import main


def body(test):
    example = "examples/robotics/double_pendulum.cdpm"
    models, _ = test.check(example)
    reduction = models.get("DoublePendulum", {}).get("index_reduction", {})
    test.expect("index 3", reduction.get("index") == 3, f"got {reduction.get('index')}")
    table = test.run(example)
    test.expect_grid(table, 5.0, 0.01)
    for rod in ("rod1_error", "rod2_error"):
        test.expect_all(f"{rod} at every row", table.column("pend." + rod), lambda value: abs(value) < 1e-7,
                        "exceed 1e-7 m^2")
    energy = table.column("pend.energy")
    test.expect_all("energy conserved", energy, lambda value: abs(value - energy[0]) < 1e-5,
                    f"differ from E(0) = {energy[0]} by more than 1e-5 J")
    x1, y1, x2, y2, u1, v1, u2, v2 = (table.column("pend." + n) for n in ("x1", "y1", "x2", "y2", "u1", "v1", "u2", "v2"))
    first = [a * c + b * d for a, b, c, d in zip(x1, y1, u1, v1)]
    second = [(a2 - a1) * (c2 - c1) + (b2 - b1) * (d2 - d1)
              for a1, b1, a2, b2, c1, d1, c2, d2 in zip(x1, y1, x2, y2, u1, v1, u2, v2)]
    test.expect_all("velocity constraint of rod 1", first, lambda value: abs(value) < 1e-6, "exceed 1e-6")
    test.expect_all("velocity constraint of rod 2", second, lambda value: abs(value) < 1e-6, "exceed 1e-6")


main("double pendulum example", body)
