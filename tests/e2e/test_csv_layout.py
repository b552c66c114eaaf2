"""The results CSV of the CLI contract: header order, names, prefixes, numbers
as the shortest decimals that read back (issue 14), and one row per output
instant from 0 to StopTime."""
import math

from e2e_support import Test, model

test = Test()

run = test.run("run", model("layout.cdpm"), "--model", "Layout", "--stop", "0.0255", "--rtol", "1e-10", "--atol", "1e-12")
if test.check_code(run, 0, "Layout model"):
    lines = run.stdout.splitlines()
    test.check(lines[0] == "time,s,T[0],T[1],z,o", f"header: {lines[0]!r}")
    results = run.results()
    test.check(results.times == [0, 0.01, 0.02, 0.0255], f"rows at 0, 0.01, 0.02 and StopTime: {results.times}")
    test.check(results.comments == [], "a complete run has no comment line")
    for text_row in results.text_rows:
        for text in text_row:
            shortest = repr(float(text)).removesuffix(".0")  # Python's repr is the shortest round trip
            test.check(shortest == text, f"{text!r} is written as its shortest round-trip decimal {shortest!r}")
    for t, s, t0, t1, z, o in results.rows:
        test.check_close(s, math.exp(-t), 1e-8, f"s at t = {t}")
        test.check_close(z, 2 * s, 1e-8, f"z at t = {t}")
        test.check_close(o, z + 1, 1e-12, f"o at t = {t}")
        test.check(t0 == 0.5 and t1 == 0.5, f"T[0], T[1] stay 0.5 at t = {t}")

run = test.run("run", model("layout.cdpm"))
if test.check_code(run, 0, "the file's only application runs by default"):
    results = run.results()
    test.check(results.names == ["time", "first.w", "second.w"], f"component prefixes: {results.names}")
    test.check(results.times == [0, 0.01, 0.02, 0.0255], f"StopTime from the application: {results.times}")
    for t, w1, w2 in results.rows:
        test.check_close(w1, t, 1e-12, "first.w = t")
        test.check_close(w2, 1 + t, 1e-12, "second.w = 1 + t")

run = test.run("run", model("layout.cdpm"), "--stop", "0.01", "--output-step", "0.003")
if test.check_code(run, 0, "output step 0.003"):
    times = run.results().times
    expected = [0, 0.003, 0.006, 0.009, 0.01]
    test.check(len(times) == 5 and all(abs(a - b) < 1e-15 for a, b in zip(times, expected)), f"rows {times}")

run = test.run("run", model("layout.cdpm"), "--output-step", "0.0015")
test.check_code(run, 2, "an output step that is not a multiple of TimeStep")
test.check("not a multiple of TimeStep" in run.stderr, f"says why: {run.stderr}")

run = test.run("run", model("decay.cdpm"))
if test.check_code(run, 0, "a model alone runs in the default application"):
    times = run.results().times
    test.check(len(times) == 1001 and times[-1] == 10, f"default StopTime 10 and fs 100: {len(times)} rows, last {times[-1]}")

path = test.temporary_path(".csv")
run = test.run("run", model("decay.cdpm"), "--stop", "1", "-o", path)
if test.check_code(run, 0, "-o FILE"):
    test.check(run.stdout == "", "nothing on standard output with -o")
    with open(path) as handle:
        test.check(handle.read().splitlines()[-1].startswith("1,"), "the file ends with the row at StopTime")
test.finish()
