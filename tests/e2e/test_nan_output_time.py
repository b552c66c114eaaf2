"""An output that becomes NaN is reported where it does, not at the next
result row: y = sqrt(1.001 - time) is NaN from t = 1.001 on, and with
--output-step 0.5 the next row would be t = 1.5 (issue 14, item 16)."""
import re

from e2e_support import Test

test = Test()
folder_file = test.temporary_path(".cdpm")
with open(folder_file, "w") as handle:
    handle.write("""model M {
  state x = 1;
  output y;
  equations {
    x.ddt = -x;
    y = sqrt(1.001 - time);
  }
}
""")
out = test.temporary_path(".csv")
for solver in ["RungeKutta4", "DormandPrince", "CvodeBDF"]:
    run = test.run("run", folder_file, "--solver", solver, "--stop", "2", "--output-step", "0.5", "-o", out)
    test.check_code(run, 3, f"{solver}: NaN output")
    match = re.search(r"failed at t = ([0-9.eE+-]+)", run.stderr)
    if test.check(match is not None, f"{solver}: the failure time in {run.stderr!r}"):
        # TimeStep is 0.001 (the default): the NaN is met within one step of t = 1.001.
        test.check_close(float(match.group(1)), 1.001, 0.0011, f"{solver}: failure time")
    test.check("'y'" in run.stderr, f"{solver}: names the output y: {run.stderr!r}")
    with open(out) as handle:
        lines = handle.read().splitlines()
    test.check(lines[-1].startswith("# run failed:"), f"{solver}: the file is marked: {lines[-1]!r}")
    rows = [line for line in lines[1:] if not line.startswith("#")]
    test.check([float(r.split(",")[0]) for r in rows] == [0.0, 0.5, 1.0], f"{solver}: rows 0, 0.5 and 1 kept: {rows}")
test.finish()
