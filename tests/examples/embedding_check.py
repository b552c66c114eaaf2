"""The embedding example (examples/embedding) against the closed form.

It loads decay.cdpm through include/cdpm/cdpm.h, sets k and runs RungeKutta4
with TimeStep 0.001 to t = 1; x(1) = exp(-k), and RK4's global error at that
step is below 1e-12 for k = 2.5. A second k shows the parameter is set, not fixed.
"""
import math
import subprocess
import sys

example, root = sys.argv[1], sys.argv[2]
failures = []
for k in (2.5, 0.5):
    run = subprocess.run([example, f"{root}/examples/embedding/decay.cdpm", str(k)], capture_output=True, text=True,
                         timeout=60)
    if run.returncode != 0:
        failures.append(f"k = {k}: exit {run.returncode}: {run.stderr}")
        continue
    fields = dict(item.split("=") for item in run.stdout.split())
    time, x = float(fields["time"]), float(fields["x"])
    if time != 1.0:
        failures.append(f"k = {k}: the last row is at t = {time}, expected 1")
    if abs(x - math.exp(-k)) > 1e-12:
        failures.append(f"k = {k}: x(1) = {x!r}, closed form {math.exp(-k)!r}")
for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
