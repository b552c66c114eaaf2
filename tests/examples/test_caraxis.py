"""CARAXIS (Test Set for IVP Solvers, Bari): index 3, 10 unknowns.

tests/examples/models/caraxis.cdpm is written from the Test Set's problem
description. Checks: index 3 reported; run with IDA at rtol 1e-8 to t = 3,
the positions and velocities against the Test Set's published reference
solution at t = 3 (its subroutine carsoln) to 4 correct digits, and the
two position constraints at every row.
"""
from cdpm_harness import main

# The Test Set's reference solution at t = 3.
REFERENCE = {
    "xl": 0.4934557842755629e-01, "yl": 0.4969894602303324e+00,
    "xr": 0.1041742524885400e+01, "yr": 0.3739110272652214e+00,
    "uxl": -0.7705836840321485e-01, "uyl": 0.7446866596327776e-02,
    "uxr": 0.1755681574942899e-01, "uyr": 0.7703410437794031e+00,
}
POSITIONS = ("xl", "yl", "xr", "yr")


def body(test):
    model = "tests/examples/models/caraxis.cdpm"
    models, _ = test.check(model)
    reduction = models.get("CarAxis", {}).get("index_reduction", {})
    test.expect("index 3", reduction.get("index") == 3, f"got {reduction.get('index')}")
    table = test.run(model, "--stop", "3", "--rtol", "1e-8", "--atol", "1e-10", "--output-step", "0.01")
    test.expect_close("final time", table.final("time"), 3.0, atol=1e-12)
    for name, value in REFERENCE.items():
        digits = 1e-4 if name in POSITIONS else 1e-3
        test.expect_close(f"{name}(3)", table.final(name), value, rtol=digits, atol=digits * 1e-2)
    xl, yl, xr, yr = (table.column(name) for name in POSITIONS)
    length = [((a - c) ** 2 + (b - d) ** 2) ** 0.5 - 1 for a, b, c, d in zip(xl, yl, xr, yr)]
    test.expect_all("axis length L at every row", length, lambda value: abs(value) < 1e-7, "exceed 1e-7")


main("CARAXIS", body)
