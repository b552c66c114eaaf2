#!/usr/bin/python3
"""Accuracy and cost of index reduction on its yardsticks, as docs/solvers.md
reports them: the Cartesian pendulum of examples/robotics (10 s released
horizontally) on five algorithms, with the rod error at every row and the
angle against the angle ODE solved by SciPy (tests/examples/reference/
cartesian_pendulum.py), and CARAXIS (tests/examples/models/caraxis.cdpm)
against the Test Set's reference at t = 3, in correct digits.

Run from the repository root: /usr/bin/python3 bench/index_reduction_accuracy.py build/compiler/driver/cdpm
"""
import csv
import math
import os
import subprocess
import sys
import tempfile
import time
cdpm = sys.argv[1]
ref = {1: -1.4050273115247884, 2: 0.9166475896631618, 3: -0.1775836983041005, 4: -0.6157410432329476, 5: 1.229451811485532,
       6: -1.5390945241970917, 7: 1.518231340282597, 8: -1.167718275733012, 9: 0.5217219123605737, 10: 0.27868067357029846}
def run(path, *args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "r.csv")
        t0 = time.perf_counter()
        p = subprocess.run([cdpm, "run", path, *args, "-o", out, "--stats"], capture_output=True, text=True)
        wall = time.perf_counter() - t0
        rows = [r for r in csv.reader(l for l in open(out) if not l.startswith("#"))]
        stats = [l.strip() for l in p.stderr.splitlines() if "steps" in l and "(" in l]
        return rows[0], [[float(v) for v in r] for r in rows[1:]], stats, wall, p.returncode
ex = "examples/robotics/cartesian_pendulum.cdpm"
for label, args in [("IDA", []), ("CvodeBDF", ["--solver-type", "ODE", "--solver", "CvodeBDF", "--rtol", "1e-8", "--atol", "1e-10"]),
                    ("Rosenbrock4", ["--solver-type", "ODE", "--solver", "Rosenbrock4", "--rtol", "1e-8", "--atol", "1e-10"]),
                    ("RungeKutta4", ["--solver-type", "ODE", "--solver", "RungeKutta4"]),
                    ("DormandPrince", ["--solver-type", "ODE", "--solver", "DormandPrince", "--rtol", "1e-8", "--atol", "1e-10"])]:
    names, rows, stats, wall, rc = run(ex, *args)
    i = {n: k for k, n in enumerate(names)}
    err = max(abs(r[i["pendulum.rod_error"]]) for r in rows)
    aerr = 0
    for r in rows:
        t = r[0]
        if abs(t - round(t)) < 1e-9 and round(t) in ref:
            aerr = max(aerr, abs(math.atan2(r[i["pendulum.x"]], -r[i["pendulum.y"]]) - ref[round(t)]))
    print(f"{label}: rc {rc}, max |x^2+y^2-L^2| {err:.2g}, max angle error at t=1..10 {aerr:.2g}, wall {wall:.3f} s; {stats[0] if stats else ''}")
REF = {"xl": 0.4934557842755629e-01, "yl": 0.4969894602303324e+00, "xr": 0.1041742524885400e+01, "yr": 0.3739110272652214e+00}
names, rows, stats, wall, rc = run("tests/examples/models/caraxis.cdpm", "--stop", "3", "--rtol", "1e-8", "--atol", "1e-10", "--output-step", "0.01")
i = {n: k for k, n in enumerate(names)}
digits = {k: -math.log10(abs(rows[-1][i[k]] - v) / abs(v)) for k, v in REF.items()}
print("CARAXIS IDA rtol 1e-8: correct digits at t=3:", {k: round(d, 1) for k, d in digits.items()}, f"wall {wall:.3f} s", stats)
