"""--vars writes only the result columns it names, in the order given: names,
and patterns whose '*' stands for any text (`T[*]`), each column once, `time`
always first; in an application, a model and a system's combined results. A
name or pattern that matches nothing is a usage error with a suggestion, and
--vars with --split-results is refused."""
import math
import os

from e2e_support import Test, Results

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLE_HOLD = os.path.join(HERE, "..", "..", "examples", "systems", "sample_hold.cdpm")
MODEL = """
model Decays {
  const n = 12;
  parameter k = 1;
  state T[n] = 1, x = 2;
  output y = 3*x;
  equations {
    for i in 0..n { T[i].ddt = -(i + 1)*k*T[i]; }
    x.ddt = -x;
  }
}
"""

test = Test()
path = test.temporary_path(".cdpm")
with open(path, "w") as handle:
    handle.write(MODEL)
arguments = ["run", path, "--solver", "DormandPrince", "--set", "RelativeTolerance=1e-10", "--stop", "1"]

run = test.run(*arguments, "--vars", "y,T[1*],x,T[10]")
if test.check_code(run, 0, "--vars with names and a pattern"):
    results = Results(run.stdout)
    test.check(results.names == ["time", "y", "T[1]", "T[10]", "T[11]", "x"],
               f"the columns in the order given, each once, T[1*] in the results' order: {results.names}")
    for name, rate, start in [("T[1]", 2, 1), ("T[10]", 11, 1), ("T[11]", 12, 1), ("x", 1, 2), ("y", 1, 6)]:
        worst = max(abs(v - start * math.exp(-rate * t)) for t, v in zip(results.times, results.column(name)))
        test.check(worst <= 1e-7, f"{name} is {start} e^-{rate}t within 1e-7 ({worst:.2g})")
    everything = test.run(*arguments)
    if test.check_code(everything, 0, "the same run without --vars"):
        full = Results(everything.stdout)
        test.check(all(results.column(name) == full.column(name) for name in results.names[1:]),
                   "each selected column equals the same column of the whole results")

run = test.run(*arguments, "--vars", "T[*]")
if test.check_code(run, 0, "--vars T[*]"):
    test.check(Results(run.stdout).names == ["time"] + [f"T[{i}]" for i in range(12)],
               "T[*] is every element of T")

run = test.run(*arguments, "--vars", "yy")
if test.check_code(run, 2, "--vars naming no column"):
    test.check("--vars: no result column 'yy'" in run.stderr and "did you mean 'y'" in run.stderr,
               f"names the column and suggests one: {run.stderr!r}")
run = test.run(*arguments, "--vars", "T[2*]x")
if test.check_code(run, 2, "--vars with a pattern matching nothing"):
    test.check("'T[2*]x' matches no result column" in run.stderr, f"names the pattern: {run.stderr!r}")

run = test.run("run", SAMPLE_HOLD, "--stop", "0.05", "--vars", "ctrl.*,plant.plant.x")
if test.check_code(run, 0, "--vars on a system's combined results"):
    results = Results(run.stdout)
    test.check(results.names == ["time", "ctrl.feedback.u", "plant.plant.x"],
               f"the controller's column, then the plant's x: {results.names}")
    test.check(len(results.rows) == 6, f"a row every 10 ms: {len(results.rows)}")
run = test.run("run", SAMPLE_HOLD, "--stop", "0.05", "--vars", "plant.plant.x", "--split-results",
               "-o", test.temporary_path(".csv"))
if test.check_code(run, 2, "--vars with --split-results"):
    test.check("leave out --split-results" in run.stderr, f"says what to do: {run.stderr!r}")
test.finish()
